tele3d_add_test(geometry DEVICE test_geometry.cpp LIBS tele3d_kernels)
