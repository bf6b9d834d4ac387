tele3d_add_test(io HOST test_sequence_writer.cpp test_real_data.cpp test_bad_input.cpp test_cli.cpp
  test_writers.cpp test_tum_association.cpp LIBS tele3d_io ${OpenCV_LIBS})
