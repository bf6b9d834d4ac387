target_sources(tele3d_kernels PRIVATE geometry.cpp geometry_cpu.cpp)
if(TELE3D_CUDA)
  target_sources(tele3d_kernels PRIVATE geometry_cuda.cu)
endif()
