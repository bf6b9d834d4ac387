tele3d_add_test(results HOST test_gpu_results.cpp test_table_4_1.cpp LIBS tele3d_eval)
