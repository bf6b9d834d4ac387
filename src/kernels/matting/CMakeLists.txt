target_sources(tele3d_kernels PRIVATE block_matting.cpp block_matting_cpu.cpp image_cg_cpu.cpp)
if(TELE3D_CUDA)
  target_sources(tele3d_kernels PRIVATE block_matting_cuda.cu block_windows_cuda.cu)
endif()
