# synth_device_tests: the sensor model and ground truth measured on generated output (datasets
# only). synth_tests: the `tele3d synth` command line (needs TELE3D_BIN).
tele3d_add_test(synth DEVICE test_synth_model.cpp LIBS tele3d_datasets)
tele3d_add_test(synth HOST test_synth_cli.cpp LIBS tele3d_datasets)
