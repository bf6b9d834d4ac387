tele3d_add_test(synth DEVICE test_synth_model.cpp LIBS tele3d_datasets)
