# Algorithms of this area (stages with options); core and kernels only, no OpenCV/PCL/Ceres.
