# tele3d_bench: Google Benchmark cases for every stage on every available backend.
# It links only the dependency-light layers (core, kernels, algorithms, datasets), so the binary
# built here runs on a bare CUDA machine; libbenchmark's shared library is copied beside it and
# found through RPATH $ORIGIN. Each area adds its bench_<area>.cpp to the list below.
find_package(benchmark REQUIRED)
add_executable(tele3d_bench
  bench_depth.cpp
  bench_geometry.cpp
  bench_synth.cpp
  bench_matting.cpp
  bench_foreground.cpp
  bench_pipeline.cpp
)
target_include_directories(tele3d_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tele3d_bench PRIVATE tele3d_kernels benchmark::benchmark benchmark::benchmark_main)
set_target_properties(tele3d_bench PROPERTIES BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
get_target_property(_bench_lib benchmark::benchmark IMPORTED_LOCATION_RELEASE)
if(NOT _bench_lib)
  get_target_property(_bench_lib benchmark::benchmark IMPORTED_LOCATION_NONE)
endif()
if(_bench_lib)
  get_filename_component(_bench_real ${_bench_lib} REALPATH)
  get_filename_component(_bench_soname ${_bench_lib} NAME)
  add_custom_command(TARGET tele3d_bench POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_bench_real} $<TARGET_FILE_DIR:tele3d_bench>/libbenchmark.so.1debian)
endif()
target_link_libraries(tele3d_bench PRIVATE tele3d_matting)  # matting
target_link_libraries(tele3d_bench PRIVATE tele3d_datasets)  # synth
# depth: tele3d_bench needs the algorithms library; the OpenCV comparison is a host benchmark.
target_link_libraries(tele3d_bench PRIVATE tele3d_depth)
add_executable(tele3d_host_bench bench_depth_host.cpp)
target_include_directories(tele3d_host_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tele3d_host_bench PRIVATE tele3d_depth ${OpenCV_LIBS} benchmark::benchmark benchmark::benchmark_main)
# The GPU soak (src/matting/soak.h): light layers only, runs on the bare GPU machine.
add_executable(tele3d_soak soak_main.cpp)
target_link_libraries(tele3d_soak PRIVATE tele3d_matting tele3d_datasets CLI11::CLI11)
# Smoke test: every benchmark case once (catches a case that throws; no timing is checked).
add_test(NAME bench_smoke COMMAND tele3d_bench --benchmark_min_time=0.000001 --benchmark_repetitions=1)
