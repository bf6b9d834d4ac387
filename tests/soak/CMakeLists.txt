tele3d_add_test(soak HOST test_soak.cpp LIBS tele3d_matting)
