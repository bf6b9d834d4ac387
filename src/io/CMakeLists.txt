# Readers and writers of sequences, images, point clouds and reports (OpenCV, OpenEXR, JSON).
add_library(tele3d_io STATIC output_dir.cpp environment.cpp
  image_io.cpp sequence_writer.cpp open_sequence.cpp native_reader.cpp tum_reader.cpp
  pairs_reader.cpp file_list_reader.cpp ply_writer.cpp table_io.cpp cli_options.cpp depth_stats.cpp)
target_link_libraries(tele3d_io PUBLIC tele3d_core nlohmann_json::nlohmann_json CLI11::CLI11
                                PRIVATE ${OpenCV_LIBS} OpenEXR::OpenEXR)
target_include_directories(tele3d_io PUBLIC ${OpenCV_INCLUDE_DIRS})
