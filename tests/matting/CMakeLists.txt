tele3d_add_test(matting DEVICE test_laplacian.cpp test_block_solver.cpp test_partition.cpp
  test_closed_form.cpp test_temporal.cpp test_colour_denoise.cpp test_still_alpha.cpp test_plate_prior.cpp LIBS tele3d_matting tele3d_kernels)
tele3d_add_test(matting HOST test_matte_metrics.cpp test_info_flow.cpp test_cli_matte_alpha.cpp test_cli_reproduce_matte.cpp
  test_temporal_options.cpp test_image_cg.cpp
  LIBS tele3d_eval tele3d_baselines tele3d_matting ${OpenCV_LIBS})
