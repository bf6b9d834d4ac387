# Algorithms of this area (stages with options); core and kernels only, no OpenCV/PCL/Ceres.
add_library(tele3d_depth STATIC
  options.cpp depth_filter.cpp bilateral.cpp msda.cpp rs_filters.cpp methods.cpp)
target_link_libraries(tele3d_depth PUBLIC tele3d_kernels tele3d_core)
target_include_directories(tele3d_depth PUBLIC ${PROJECT_SOURCE_DIR}/src)
