# Metrics, surface fits and reports (OpenCV, Ceres, JSON). Each task adds its own sources below.
add_library(tele3d_eval STATIC report.cpp)
target_link_libraries(tele3d_eval PUBLIC tele3d_io tele3d_core Ceres::ceres ${OpenCV_LIBS})
target_sources(tele3d_eval PRIVATE surface_fit.cpp filter_metrics.cpp shaded_mesh.cpp)  # filtereval
target_sources(tele3d_eval PRIVATE filter_region.cpp filter_eval.cpp filter_factory.cpp
                                   filter_util.cpp)  # filtereval
target_sources(tele3d_eval PRIVATE filter_reproduce.cpp)  # filtereval
target_sources(tele3d_eval PRIVATE filter_ablation.cpp)  # depth3
target_link_libraries(tele3d_eval PUBLIC tele3d_baselines tele3d_datasets)  # filtereval
set_source_files_properties(filter_util.cpp PROPERTIES
  COMPILE_DEFINITIONS "TELE3D_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")  # filtereval: scripts/
target_sources(tele3d_eval PRIVATE masks_metrics.cpp masks_eval.cpp)  # foreground
target_link_libraries(tele3d_eval PUBLIC tele3d_matting)  # foreground: stages 1-3
target_sources(tele3d_eval PRIVATE matte_metrics.cpp)  # matting
target_sources(tele3d_eval PRIVATE matte_methods.cpp matte_eval.cpp)  # matting2: eval matte
target_sources(tele3d_eval PRIVATE matte_reproduce.cpp table_4_1.cpp)  # matting3: reproduce matte
target_sources(tele3d_eval PRIVATE synthetic_io.cpp demo_report.cpp)  # lead: tele3d demo
target_sources(tele3d_eval PRIVATE gpu_results.cpp)  # lead: recorded GPU runs, oldest first
