# Two test executables:
#  - tele3d_device_tests: core, kernels, algorithms and datasets only (static gtest, static
#    cudart), parameterised over the available devices; built here, it runs as-is on a bare
#    CUDA machine (no OpenCV/PCL/Ceres there).
#  - tele3d_host_tests: io, eval, baselines and the tele3d command (needs the Debian libraries).
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(tele3d_device_tests
  core/test_image.cpp
  kernels/test_geometry.cpp
)
target_include_directories(tele3d_device_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tele3d_device_tests PRIVATE tele3d_kernels GTest::gtest GTest::gtest_main)
gtest_discover_tests(tele3d_device_tests DISCOVERY_MODE PRE_TEST
                     PROPERTIES ENVIRONMENT "TELE3D_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
