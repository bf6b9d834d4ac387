# Foreground extraction kernels (thesis ch. 4.2-4.4): GMM background subtraction, NMD shadow
# detection and hole filling, mask fusion, morphology and trimap.
target_sources(tele3d_kernels PRIVATE foreground.cpp gmm_cpu.cpp nmd_cpu.cpp mask_cpu.cpp)
if(TELE3D_CUDA)
  target_sources(tele3d_kernels PRIVATE gmm_cuda.cu nmd_cuda.cu mask_cuda.cu)
endif()
