target_sources(tele3d_kernels PRIVATE depth_filter.cpp depth_filter_cpu.cpp)
if(TELE3D_CUDA)
  target_sources(tele3d_kernels PRIVATE depth_filter_cuda.cu)
endif()
