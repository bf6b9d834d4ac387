#include "eval/surface_fit.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <ceres/ceres.h>

namespace t3d::eval {
namespace {

// Mean and scatter (covariance * n) of the selected points.
void mean_scatter(const Points& pts, const std::vector<int>& idx, Eigen::Vector3d& mean,
                  Eigen::Matrix3d& scatter) {
  const std::size_t n = idx.empty() ? pts.size() : idx.size();
  auto at = [&](std::size_t i) -> const Eigen::Vector3d& { return idx.empty() ? pts[i] : pts[idx[i]]; };
  mean.setZero();
  for (std::size_t i = 0; i < n; ++i) mean += at(i);
  mean /= double(n);
  scatter.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d q = at(i) - mean;
    scatter += q * q.transpose();
  }
}

Plane oriented(Eigen::Vector3d n, const Eigen::Vector3d& on_plane) {
  n.normalize();
  if (n.z() > 0) n = -n;
  return {n, -n.dot(on_plane)};
}

std::vector<int> inliers_of(const Points& pts, const Plane& pl, double thr) {
  std::vector<int> in;
  for (int i = 0; i < int(pts.size()); ++i)
    if (std::abs(pl.signed_distance(pts[i])) <= thr) in.push_back(i);
  return in;
}

// Orthogonal distance of p to the cylinder with axis normalize(a0 + t0 u + t1 v) through
// c0 + s0 u + s1 v, radius r. Parameters x = {t0, t1, s0, s1, r}.
struct CylinderResidual {
  CylinderResidual(const Eigen::Vector3d& p, const Eigen::Vector3d& a0, const Eigen::Vector3d& u,
                   const Eigen::Vector3d& v, const Eigen::Vector3d& c0)
      : p(p), a0(a0), u(u), v(v), c0(c0) {}
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    Eigen::Matrix<T, 3, 1> a = a0.cast<T>() + u.cast<T>() * x[0] + v.cast<T>() * x[1];
    a /= a.norm();
    const Eigen::Matrix<T, 3, 1> c = c0.cast<T>() + u.cast<T>() * x[2] + v.cast<T>() * x[3];
    const Eigen::Matrix<T, 3, 1> q = p.cast<T>() - c;
    const Eigen::Matrix<T, 3, 1> perp = q - a * a.dot(q);
    // sqrt of a small epsilon-regularised square: differentiable at the axis.
    residual[0] = ceres::sqrt(perp.squaredNorm() + T(1e-18)) - x[4];
    return true;
  }
  Eigen::Vector3d p, a0, u, v, c0;
};

}  // namespace

Plane fit_plane_least_squares(const Points& pts, const std::vector<int>& indices) {
  const std::size_t n = indices.empty() ? pts.size() : indices.size();
  if (n < 3) throw std::invalid_argument("plane fit needs at least 3 points");
  Eigen::Vector3d mean;
  Eigen::Matrix3d scatter;
  mean_scatter(pts, indices, mean, scatter);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter);
  return oriented(es.eigenvectors().col(0), mean);  // eigenvalues ascend
}

PlaneFit fit_plane(const Points& pts, const PlaneFitOptions& o) {
  if (pts.size() < 3) throw std::invalid_argument("plane fit needs at least 3 points");
  std::mt19937 rng(o.seed);
  std::uniform_int_distribution<int> pick(0, int(pts.size()) - 1);
  Plane best;
  std::size_t best_count = 0;
  // Count inliers on a fixed subsample for speed on large clouds; the refit uses all points.
  const int stride = std::max<int>(1, int(pts.size() / 20000));
  for (int it = 0; it < o.iterations; ++it) {
    const auto& a = pts[pick(rng)];
    const auto& b = pts[pick(rng)];
    const auto& c = pts[pick(rng)];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    const Plane h = oriented(n, a);
    std::size_t count = 0;
    for (std::size_t i = 0; i < pts.size(); i += stride)
      count += std::abs(h.signed_distance(pts[i])) <= o.inlier_threshold_m;
    if (count > best_count) {
      best_count = count;
      best = h;
    }
  }
  PlaneFit fit;
  if (best_count < 3) {  // degenerate sampling: fall back to all points
    fit.plane = fit_plane_least_squares(pts);
  } else {
    fit.plane = best;
    for (int round = 0; round < 2; ++round) {
      auto in = inliers_of(pts, fit.plane, o.inlier_threshold_m);
      if (in.size() < 3) break;
      fit.plane = fit_plane_least_squares(pts, in);
    }
  }
  fit.inliers = inliers_of(pts, fit.plane, o.inlier_threshold_m);
  double ss = 0;
  for (int i : fit.inliers) ss += std::pow(fit.plane.signed_distance(pts[i]), 2);
  fit.rms_inliers = fit.inliers.empty() ? 0 : std::sqrt(ss / double(fit.inliers.size()));
  return fit;
}

Cylinder initial_cylinder(const Points& pts, const Points& normals) {
  if (pts.size() < 6) throw std::invalid_argument("cylinder fit needs at least 6 points");
  Eigen::Vector3d axis;
  Eigen::Vector3d mean;
  Eigen::Matrix3d scatter;
  if (normals.size() >= 3) {
    Eigen::Matrix3d nn = Eigen::Matrix3d::Zero();
    for (const auto& n : normals) nn += n * n.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(nn);
    axis = es.eigenvectors().col(0);
  } else {
    mean_scatter(pts, {}, mean, scatter);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(scatter);
    axis = es.eigenvectors().col(2);
  }
  axis.normalize();
  // Orthonormal basis (u, v) of the plane orthogonal to the axis; Kasa circle fit in it:
  // x^2 + y^2 = 2 a x + 2 b y + c, r^2 = c + a^2 + b^2.
  Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& p : pts) {
    const double x = p.dot(u), y = p.dot(v);
    const Eigen::Vector3d row(2 * x, 2 * y, 1);
    A += row * row.transpose();
    rhs += row * (x * x + y * y);
  }
  const Eigen::Vector3d sol = A.ldlt().solve(rhs);
  Cylinder c;
  c.axis = axis;
  c.point = u * sol(0) + v * sol(1);
  c.radius = std::sqrt(std::max(0.0, sol(2) + sol(0) * sol(0) + sol(1) * sol(1)));
  return c;
}

Cylinder fit_cylinder(const Points& pts, const CylinderFitOptions& o,
                      const std::optional<Cylinder>& init) {
  if (pts.size() < 6) throw std::invalid_argument("cylinder fit needs at least 6 points");
  const Cylinder c0 = init ? *init : initial_cylinder(pts);
  const Eigen::Vector3d a0 = c0.axis.normalized();
  const Eigen::Vector3d u = a0.unitOrthogonal(), v = a0.cross(u);
  double x[5] = {0, 0, 0, 0, c0.radius};
  ceres::Problem problem;
  // Subsample large clouds (every k-th point) to keep the fit fast; the result is evaluated on all.
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 30000);
  for (std::size_t i = 0; i < pts.size(); i += stride) {
    auto* cost = new ceres::AutoDiffCostFunction<CylinderResidual, 1, 5>(
        new CylinderResidual(pts[i], a0, u, v, c0.point));
    problem.AddResidualBlock(cost, new ceres::HuberLoss(o.huber_m), x);
  }
  ceres::Solver::Options so;
  so.max_num_iterations = o.max_iterations;
  so.linear_solver_type = ceres::DENSE_QR;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  Cylinder c;
  c.axis = (a0 + u * x[0] + v * x[1]).normalized();
  c.point = c0.point + u * x[2] + v * x[3];
  // Move the reference point to the foot of the perpendicular from the origin for a canonical form.
  c.point -= c.axis * c.axis.dot(c.point);
  c.radius = std::abs(x[4]);
  return c;
}

}  // namespace t3d::eval
