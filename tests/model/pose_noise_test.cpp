#include "mog/model/pose_noise.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::model {
namespace {

TEST(PoseNoise, StandardNormalHasUnitVarianceAndIsSeeded) {
  Rng rng(1);
  double sum = 0.0, sum2 = 0.0;
  std::size_t beyond3 = 0;
  constexpr int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = standard_normal(rng);
    sum += z;
    sum2 += z * z;
    beyond3 += std::abs(z) > 3.0 ? 1u : 0u;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(static_cast<double>(beyond3) / n, 0.0027, 0.0005);
  Rng a(9), b(9);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(standard_normal(a), standard_normal(b));
}

TEST(PoseNoise, PerturbsEachCoordinateBySigma) {
  Rng rng(3);
  const geom::Pose2 p{0.1, -0.2, 0.3};
  EXPECT_EQ(perturb_pose(p, {}, rng), p);
  double sx = 0.0, st = 0.0;
  constexpr int n = 20000;
  for (int i = 0; i < n; ++i) {
    const geom::Pose2 q = perturb_pose(p, {0.002, 0.05}, rng);
    sx += (q.x - p.x) * (q.x - p.x);
    st += (q.theta - p.theta) * (q.theta - p.theta);
  }
  EXPECT_NEAR(std::sqrt(sx / n), 0.002, 4e-5);
  EXPECT_NEAR(std::sqrt(st / n), 0.05, 1e-3);
}

TEST(PoseNoise, ValidatesSigma) {
  EXPECT_NO_THROW(validate_pose_sigma({0.001, 0.02}, "--pose-sigma"));
  for (const PoseSigma bad : {PoseSigma{-0.001, 0.0}, PoseSigma{0.0, -1.0}, PoseSigma{0.05, 0.0}, PoseSigma{0.0, 0.6},
                              PoseSigma{std::numeric_limits<double>::quiet_NaN(), 0.0}}) {
    try {
      validate_pose_sigma(bad, "--pose-sigma");
      FAIL();
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "--pose-sigma");
    }
  }
}

}  // namespace
}  // namespace mog::model
