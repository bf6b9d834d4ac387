#pragma once
// The CPU loop of the one-kernel-two-backends pattern: calls f(x, y) for every pixel of a
// width x height grid, rows spread over OpenMP threads. Its CUDA twin is parallel_for_cuda.cuh;
// both cover exactly [0, width) x [0, height), so a kernel body sees the same range on each.
namespace t3d {

template <class F>
void parallel_for_2d_cpu(int width, int height, const F& f) {
#pragma omp parallel for schedule(static)
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) f(x, y);
}

}  // namespace t3d
