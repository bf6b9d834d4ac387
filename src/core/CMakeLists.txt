configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/build_info_generated.h @ONLY)
# The commit is taken at build time (write_build_commit.cmake), the rest at configure time.
set(TELE3D_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/core/build_commit_generated.h)
add_custom_target(tele3d_build_commit
                  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${TELE3D_COMMIT_HEADER}
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_build_commit.cmake
                  BYPRODUCTS ${TELE3D_COMMIT_HEADER}
                  VERBATIM)
add_library(tele3d_core STATIC device.cpp memory.cpp intrinsics.cpp frame.cpp build_info.cpp)
add_dependencies(tele3d_core tele3d_build_commit)
target_include_directories(tele3d_core PUBLIC ${PROJECT_SOURCE_DIR}/src
                                              ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tele3d_core PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
if(TELE3D_CUDA)
  target_compile_definitions(tele3d_core PUBLIC TELE3D_WITH_CUDA=1)
  target_link_libraries(tele3d_core PUBLIC CUDA::cudart_static)
endif()
