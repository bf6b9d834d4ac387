#pragma once
// T3D_HD marks functions that are compiled for both the host and the CUDA device.
// Kernel bodies in *_impl.h use it so one source serves both backends.
#if defined(__CUDACC__)
#define T3D_HD __host__ __device__
#define T3D_DEVICE_CODE 1
#else
#define T3D_HD
#endif
