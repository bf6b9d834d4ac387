# Layers (DESIGN.md): core -> kernels -> algorithms (depth, matting, scene) -> io/eval/baselines.
# core, kernels and the algorithms never include OpenCV, PCL or Ceres headers.
add_subdirectory(core)
add_subdirectory(kernels)
add_subdirectory(depth)
add_subdirectory(matting)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(baselines)
