# Filter evaluation (issue 4): surface fits, metrics, renderer, the eval/reproduce commands.
tele3d_add_test(filtereval HOST test_surface_fit.cpp test_filter_metrics.cpp test_shaded_mesh.cpp
                test_filter_eval.cpp test_cli.cpp test_gpu_results.cpp test_cli_reproduce_filter.cpp
                LIBS tele3d_eval tele3d_io)
