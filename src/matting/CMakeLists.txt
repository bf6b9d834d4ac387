# Algorithms of this area (stages with options); core and kernels only, no OpenCV/PCL/Ceres.
# Foreground extraction stages 1-3 (thesis 4.2-4.4); the temporal matting stage adds its files
# with another target_sources line.
add_library(tele3d_matting STATIC
  background_model.cpp preprocess.cpp trimap.cpp foreground_pipeline.cpp)
target_link_libraries(tele3d_matting PUBLIC tele3d_kernels tele3d_core)
# Closed-form and temporal matting (thesis 4.5), trimap partitioning ("matting" helper).
target_sources(tele3d_matting PRIVATE trimap_blocks.cpp trimap_blocks_plan.cpp closed_form.cpp
  closed_form_laplacian.cpp closed_form_foreground.cpp temporal_matting.cpp online_matting.cpp
  colour_denoiser.cpp still_alpha.cpp
  method_spec.cpp)
# Long-run (soak) measurement shared by `tele3d bench soak` and the GPU soak binary.
target_sources(tele3d_matting PRIVATE soak.cpp)
target_link_libraries(tele3d_matting PUBLIC nlohmann_json::nlohmann_json)
