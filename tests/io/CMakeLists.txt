tele3d_add_test(io HOST test_sequence_writer.cpp LIBS tele3d_io)
