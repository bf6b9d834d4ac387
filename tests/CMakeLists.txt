# Test executables, one or two per area (each area owns its tests/<area>/CMakeLists.txt):
#   tele3d_add_test(NAME DEVICE sources...)  core, kernels, algorithms and datasets only (static
#       gtest, static cudart); parameterised over the available devices. Built here, it runs
#       as-is on a bare CUDA machine (no OpenCV/PCL/Ceres there): scripts/device_run.sh runs
#       every bin/*_device_tests.
#   tele3d_add_test(NAME HOST sources... LIBS libs...)  may use io, eval, baselines, the tool.
find_package(GTest REQUIRED)
include(GoogleTest)

function(tele3d_add_test name kind)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  if(kind STREQUAL "DEVICE")
    set(exe ${name}_device_tests)
  else()
    set(exe ${name}_tests)
  endif()
  add_executable(${exe} ${T_UNPARSED_ARGUMENTS})
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${exe} PRIVATE ${T_LIBS} tele3d_core GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${exe} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "TELE3D_DATA=${PROJECT_SOURCE_DIR}/../shared/data"
               ENVIRONMENT_MODIFICATION "TELE3D_BIN=set:${CMAKE_BINARY_DIR}/bin/tele3d")
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(filtereval)
add_subdirectory(foreground)
add_subdirectory(matting)
add_subdirectory(freecam)
add_subdirectory(synth)
add_subdirectory(depth)
add_subdirectory(soak)
add_subdirectory(results)
