# The `tele3d` executable: thin subcommands (parse, build a pipeline, run, report).
# Each subcommand is one cmd_<name>.cpp that registers itself (see command_registry.h).
add_executable(tele3d main.cpp command_registry.cpp progress.cpp

)
target_include_directories(tele3d PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tele3d PRIVATE tele3d_io CLI11::CLI11)
target_sources(tele3d PRIVATE cmd_eval_filter.cpp cmd_reproduce_filter.cpp)  # filtereval
target_link_libraries(tele3d PRIVATE tele3d_eval)  # filtereval
target_sources(tele3d PRIVATE cmd_info.cpp cmd_convert.cpp)  # io
target_sources(tele3d PRIVATE cmd_synth.cpp)  # synth
target_link_libraries(tele3d PRIVATE tele3d_datasets)  # synth
target_sources(tele3d PRIVATE cmd_matte.cpp cmd_eval_masks.cpp foreground_cli.cpp)  # foreground
target_sources(tele3d PRIVATE matte_alpha.cpp cmd_eval_matte.cpp)  # matting2: stage 4, eval matte
target_sources(tele3d PRIVATE cmd_bench_soak.cpp cmd_reproduce_matte.cpp)  # matting3
target_link_libraries(tele3d PRIVATE tele3d_matting tele3d_eval)  # foreground
target_sources(tele3d PRIVATE cmd_filter.cpp cmd_eval_ablation.cpp)  # depth
target_sources(tele3d PRIVATE cmd_demo.cpp)  # lead
target_link_libraries(tele3d PRIVATE tele3d_baselines)  # depth
