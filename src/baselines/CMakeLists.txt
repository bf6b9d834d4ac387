# Baselines built on libraries (OpenCV ximgproc/rgbd/bgsegm/alphamat, Boost.Graph).
# Each area adds its own sources below.
add_library(tele3d_baselines STATIC registry.cpp)
target_link_libraries(tele3d_baselines PUBLIC tele3d_io tele3d_core ${OpenCV_LIBS} Boost::graph)
# depth filters (area "depth")
target_sources(tele3d_baselines PRIVATE filter_methods.cpp filter_opencv.cpp)
target_link_libraries(tele3d_baselines PUBLIC tele3d_depth)
# matting baselines (FreeCam-style graph cut)
target_sources(tele3d_baselines PRIVATE matting_freecam.cpp)
target_sources(tele3d_baselines PRIVATE matting_info_flow.cpp)  # matting2: info-flow baseline
