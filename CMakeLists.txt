cmake_minimum_required(VERSION 3.25)
project(tele3d VERSION 0.1.0 LANGUAGES C CXX)  # C: PCL's VTK needs it

# ---- options --------------------------------------------------------------------------------
option(TELE3D_WITH_CUDA "Build the CUDA backend when nvcc is found" ON)
option(TELE3D_BUILD_TESTS "Build the tests" ON)
option(TELE3D_BUILD_BENCHMARKS "Build the benchmarks" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CUDA_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# ---- CUDA: optional and automatic -----------------------------------------------------------
set(TELE3D_CUDA OFF)
if(TELE3D_WITH_CUDA)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)  # H100 / H200; override with -DCMAKE_CUDA_ARCHITECTURES=...
    endif()
    enable_language(CUDA)
    find_package(CUDAToolkit REQUIRED)
    set(CMAKE_CUDA_STANDARD 17)
    set(CMAKE_CUDA_STANDARD_REQUIRED ON)
    set(CMAKE_CUDA_RUNTIME_LIBRARY Static)
    # Same answer on both backends: no fused multiply-add contraction, IEEE division and sqrt.
    string(APPEND CMAKE_CUDA_FLAGS " --fmad=false -prec-div=true -prec-sqrt=true -Xcompiler=-ffp-contract=off")
    set(TELE3D_CUDA ON)
  else()
    message(STATUS "tele3d: nvcc not found, building the CPU backend only")
  endif()
endif()
message(STATUS "tele3d: CUDA backend ${TELE3D_CUDA} (architectures: ${CMAKE_CUDA_ARCHITECTURES})")

# Host: no floating-point contraction and no fast-math, so CPU and GPU round identically.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=off>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

# ---- dependencies (Debian packages) --------------------------------------------------------
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d ximgproc rgbd bgsegm alphamat video)
find_package(Ceres REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost REQUIRED COMPONENTS graph)
find_package(Threads REQUIRED)

add_subdirectory(src)
add_subdirectory(datasets)
add_subdirectory(tools)
if(TELE3D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TELE3D_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
