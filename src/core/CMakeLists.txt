configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/build_info_generated.h @ONLY)
add_library(tele3d_core STATIC device.cpp memory.cpp intrinsics.cpp frame.cpp build_info.cpp)
target_include_directories(tele3d_core PUBLIC ${PROJECT_SOURCE_DIR}/src
                                              ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tele3d_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
if(TELE3D_CUDA)
  target_compile_definitions(tele3d_core PUBLIC TELE3D_WITH_CUDA=1)
  target_link_libraries(tele3d_core PUBLIC CUDA::cudart_static)
endif()
