tele3d_add_test(depth DEVICE test_msda.cpp test_msda_vector.cpp test_bilateral.cpp LIBS tele3d_depth)
tele3d_add_test(depth HOST test_baselines.cpp test_ablation_table.cpp LIBS tele3d_baselines tele3d_eval)
