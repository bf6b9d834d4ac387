#pragma once
// Surface fits for the filter evaluation (thesis sec. 3.5.1): a plane by RANSAC followed by
// orthogonal least squares on the inliers, and a cylinder (axis, point, radius) by Ceres with a
// robust loss. Distances are orthogonal (Euclidean) distances to the surface, in metres.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace t3d::eval {

using Points = std::vector<Eigen::Vector3d>;

// n . p + d = 0 with |n| = 1; n points towards the camera (n.z <= 0) so signs are stable.
struct Plane {
  Eigen::Vector3d n{0, 0, -1};
  double d = 0;
  double signed_distance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
};

struct PlaneFitOptions {
  double inlier_threshold_m = 0.01;  // RANSAC inlier band (orthogonal distance)
  int iterations = 300;              // RANSAC hypotheses
  std::uint32_t seed = 1;            // deterministic sampling
};

struct PlaneFit {
  Plane plane;
  std::vector<int> inliers;  // indices into the input points (final least-squares set)
  double rms_inliers = 0;    // orthogonal RMS over the inliers, metres
};

// Orthogonal least squares (PCA: the normal is the eigenvector of the smallest eigenvalue of the
// scatter matrix). `indices` empty = all points. Needs >= 3 non-collinear points.
Plane fit_plane_least_squares(const Points& pts, const std::vector<int>& indices = {});

// RANSAC (3-point hypotheses) then least squares on the inliers, re-selecting the inliers of the
// refined plane once. Throws std::invalid_argument for fewer than 3 points.
PlaneFit fit_plane(const Points& pts, const PlaneFitOptions& options = {});

// Cylinder: points at distance `radius` from the line through `point` with unit direction `axis`.
struct Cylinder {
  Eigen::Vector3d point{0, 0, 0};
  Eigen::Vector3d axis{0, 1, 0};
  double radius = 0;
  // |(p - point) x axis| - radius (positive outside).
  double signed_distance(const Eigen::Vector3d& p) const {
    return (p - point).cross(axis).norm() - radius;
  }
};

struct CylinderFitOptions {
  double huber_m = 0.005;  // Huber loss scale: residuals beyond it count linearly (outliers)
  int max_iterations = 100;
};

// Initial guess from the data: the axis is the direction of least normal variation (eigenvector of
// the smallest eigenvalue of the scatter of the unit surface normals, which all lie orthogonal to a
// cylinder's axis); without normals, the principal direction of the points. The centre and radius
// come from a circle fitted (algebraic Kasa fit) to the points projected along the axis.
Cylinder initial_cylinder(const Points& pts, const Points& normals = {});

// Non-linear least squares of the orthogonal distances with a Huber loss, from `init` (or from
// initial_cylinder(pts)). Throws std::invalid_argument for fewer than 6 points.
Cylinder fit_cylinder(const Points& pts, const CylinderFitOptions& options = {},
                      const std::optional<Cylinder>& init = std::nullopt);

}  // namespace t3d::eval
