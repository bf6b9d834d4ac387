tele3d_add_test(results HOST test_gpu_results.cpp LIBS tele3d_eval)
