#include "mog/geom/gaussian_mass.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "test_support.hpp"

namespace mog::geom {
namespace {

double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

std::vector<Vec2> box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// a box's mass is the product of the two axes' normal probabilities, wherever the mean.
TEST(GaussianMass, ABoxIsTheProductOfItsAxes) {
  const double sigma = 0.002;
  for (const Vec2 mean : {Vec2{0.0, 0.0}, Vec2{0.001, -0.0005}, Vec2{0.01, 0.0}, Vec2{-0.004, 0.006}, Vec2{0.003, 0.0031}}) {
    const auto r = box(-0.001, -0.002, 0.003, 0.0025);
    const double expected = (phi((0.003 - mean.x) / sigma) - phi((-0.001 - mean.x) / sigma)) *
                            (phi((0.0025 - mean.y) / sigma) - phi((-0.002 - mean.y) / sigma));
    EXPECT_NEAR(gaussian_mass(r, mean, sigma), expected, 1e-13) << mean.x << " " << mean.y;
  }
}

// a large box far on one side is a half-plane: Phi of the distance; the whole plane is 1.
TEST(GaussianMass, AHalfPlaneAndTheWholePlane) {
  EXPECT_NEAR(gaussian_mass(box(0.001, -1, 1, 1), {0, 0}, 0.001), 1.0 - phi(1.0), 1e-12);
  EXPECT_NEAR(gaussian_mass(box(-1, -1, 1, 1), {0, 0}, 0.001), 1.0, 1e-12);
  EXPECT_NEAR(gaussian_mass(box(0.01, 0.01, 0.02, 0.02), {0, 0}, 0.001), 0.0, 1e-15);
  EXPECT_EQ(gaussian_mass(std::vector<Vec2>{{0, 0}, {1, 0}}, {0, 0}, 1.0), 0.0);
}

TEST(GaussianMass, WithoutSpreadItIsWhetherTheMeanIsInside) {
  const auto r = box(0, 0, 1, 1);
  EXPECT_EQ(gaussian_mass(r, {0.5, 0.5}, 0.0), 1.0);
  EXPECT_EQ(gaussian_mass(r, {1.0, 0.5}, 0.0), 0.0);  // on the boundary: not strictly inside
  EXPECT_EQ(gaussian_mass(r, {1.5, 0.5}, 0.0), 0.0);
}

// random polygons and means against a Monte Carlo count of 400 000 normal draws: within
// 4.5 standard errors of the count.
TEST(GaussianMass, RandomPolygonsAgainstMonteCarlo) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const ConvexPolygon p = test::random_convex(rng, {u(rng), u(rng)});
    const Vec2 mean{u(rng), u(rng)};
    const double sigma = 0.004 + 0.01 * (u(rng) + 0.02);
    const double exact = gaussian_mass(p.vertices(), mean, sigma);
    const int draws = 400000;
    int inside = 0;
    for (int k = 0; k < draws; ++k) {
      const Vec2 x{mean.x + sigma * n01(rng), mean.y + sigma * n01(rng)};
      inside += contains(p.vertices(), x) ? 1 : 0;
    }
    const double share = static_cast<double>(inside) / draws;
    const double se = std::sqrt(std::max(exact * (1 - exact), 1e-6) / draws);
    EXPECT_NEAR(exact, share, 4.5 * se) << "trial " << trial;
  }
}

// the decomposition does not depend on where the ring starts, and a ring with repeated
// and collinear points (as Minkowski sums give) has the same mass.
TEST(GaussianMass, RepeatedAndCollinearPointsChangeNothing) {
  const std::vector<Vec2> r{{0, 0}, {0.002, 0}, {0.003, 0.001}, {0.001, 0.003}};
  const std::vector<Vec2> rotated{{0.003, 0.001}, {0.001, 0.003}, {0, 0}, {0.002, 0}};
  const std::vector<Vec2> padded{{0, 0}, {0.001, 0}, {0.002, 0}, {0.002, 0}, {0.003, 0.001}, {0.001, 0.003}};
  const double m = gaussian_mass(r, {0.001, 0.001}, 0.001);
  EXPECT_NEAR(gaussian_mass(rotated, {0.001, 0.001}, 0.001), m, 1e-15);
  EXPECT_NEAR(gaussian_mass(padded, {0.001, 0.001}, 0.001), m, 1e-15);
}

}  // namespace
}  // namespace mog::geom
