tele3d_add_test(io HOST test_sequence_writer.cpp test_real_data.cpp test_bad_input.cpp test_cli.cpp
  test_writers.cpp test_tum_association.cpp LIBS tele3d_io ${OpenCV_LIBS})
# The CLI tests run the tool: build it first, and let the tests find it without TELE3D_BIN.
add_dependencies(io_tests tele3d)
target_compile_definitions(io_tests PRIVATE TELE3D_DEFAULT_BIN="$<TARGET_FILE:tele3d>")
