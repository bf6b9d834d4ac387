tele3d_add_test(freecam HOST test_freecam.cpp LIBS tele3d_baselines)
