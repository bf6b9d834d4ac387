# Per-pixel math written once (<name>_impl.h), with one CPU and one CUDA backend file each.
# Each area adds its sources with target_sources(); .cu files only when TELE3D_CUDA is on.
add_library(tele3d_kernels STATIC)
target_link_libraries(tele3d_kernels PUBLIC tele3d_core)
add_subdirectory(geometry)
add_subdirectory(depth_filter)
add_subdirectory(foreground)
add_subdirectory(matting)
