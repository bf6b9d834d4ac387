# Foreground extraction stages 1-3: kernels and stages on every device (parity with the CPU
# backend, analytic scenes), and host tests against OpenCV, metrics and the command line.
tele3d_add_test(foreground DEVICE test_gmm.cpp test_color_shadow.cpp test_color_deviation.cpp test_chroma_foreground.cpp test_depth_ahead.cpp test_preprocess.cpp test_trimap.cpp test_pipeline.cpp test_online_matting.cpp LIBS tele3d_matting)
tele3d_add_test(foreground HOST test_mog_opencv.cpp test_shadow_gt.cpp test_shadow_bayes.cpp test_fusion_gt.cpp test_trimap_gt.cpp test_masks_metrics.cpp test_masks_eval.cpp test_cli_matte.cpp
  LIBS tele3d_matting tele3d_datasets tele3d_eval tele3d_io ${OpenCV_LIBS})
