# tele3d_datasets: the synthetic Kinect-v1 sequence generator (CPU only; core + kernels and the
# header-only nlohmann-json for meta.json). See README.md.
add_library(tele3d_datasets STATIC
  primitives.cpp scene.cpp render.cpp sensor.cpp actor.cpp presets.cpp scenes.cpp composite.cpp)
target_include_directories(tele3d_datasets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(tele3d_datasets PUBLIC tele3d_core tele3d_kernels nlohmann_json::nlohmann_json)
