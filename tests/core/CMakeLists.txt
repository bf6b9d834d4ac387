tele3d_add_test(core DEVICE test_image.cpp)
