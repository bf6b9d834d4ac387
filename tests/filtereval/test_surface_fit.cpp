// Surface fits against analytic oracles: points sampled on a known plane / cylinder with noise and
// gross outliers; the fit must recover the generating parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eval/surface_fit.h"

using namespace t3d::eval;

TEST(PlaneFit, RecoversKnownPlaneUnderNoiseAndOutliers) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, -1.0).normalized();
  const double d = 1.4;  // n.p + d = 0
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u), origin = -d * n;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.002);
  std::uniform_real_distribution<double> coord(-0.5, 0.5), far(-0.3, 0.3);
  Points pts;
  for (int i = 0; i < 4000; ++i) pts.push_back(origin + coord(rng) * u + coord(rng) * v + noise(rng) * n);
  for (int i = 0; i < 1000; ++i)  // 20 % gross outliers, 5 to 30 cm off the plane
    pts.push_back(origin + coord(rng) * u + coord(rng) * v + (0.05 + std::abs(far(rng))) * n);
  PlaneFitOptions o;
  o.inlier_threshold_m = 0.008;
  const PlaneFit fit = fit_plane(pts, o);
  EXPECT_GT(std::abs(fit.plane.n.dot(n)), 0.9999);
  EXPECT_NEAR(fit.plane.signed_distance(origin), 0.0, 5e-4);
  EXPECT_NEAR(double(fit.inliers.size()), 4000.0, 40.0);
  EXPECT_NEAR(fit.rms_inliers, 0.002, 0.0003);
}

TEST(PlaneFit, LeastSquaresIsExactOnNoiseFreePoints) {
  Points pts = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {0.5, 0.2, 1}};
  const Plane p = fit_plane_least_squares(pts);
  EXPECT_NEAR(p.n.z(), -1.0, 1e-12);  // oriented towards the camera
  EXPECT_NEAR(p.d, 1.0, 1e-12);
  EXPECT_THROW(fit_plane_least_squares({{0, 0, 0}, {1, 1, 1}}), std::invalid_argument);
}

// The visible front half of a vertical cylinder (radius 0.4 m, axis slightly tilted) 1.5 m away.
TEST(CylinderFit, RecoversKnownAxisAndRadius) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.1, 1.0, 0.05).normalized();
  const Eigen::Vector3d centre(0.05, 0.0, 1.9);
  const double r = 0.4;
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.002);
  std::uniform_real_distribution<double> h(-0.6, 0.6), out(0.05, 0.2);
  Points pts, normals;
  for (int i = 0; i < 3000; ++i) {
    const double t = (i % 100) / 99.0 * M_PI;  // half circle
    Eigen::Vector3d radial = std::cos(t) * u + std::sin(t) * v;
    if (radial.z() > 0) radial = -radial;  // the half facing the camera
    const bool outlier = i % 25 == 0;
    pts.push_back(centre + h(rng) * axis + (r + noise(rng) + (outlier ? out(rng) : 0)) * radial);
    normals.push_back(radial);
  }
  const Cylinder init = initial_cylinder(pts, normals);
  EXPECT_GT(std::abs(init.axis.dot(axis)), 0.99);
  const Cylinder c = fit_cylinder(pts, {}, init);
  EXPECT_GT(std::abs(c.axis.dot(axis)), 0.9995);
  EXPECT_NEAR(c.radius, r, 0.004);
  // The fitted axis line passes through the true centre.
  EXPECT_LT((centre - c.point).cross(c.axis).norm(), 0.005);
  // Orthogonal distance of an inlier sample is within the noise.
  EXPECT_LT(std::abs(c.signed_distance(centre + r * (-v))), 0.005);
}
