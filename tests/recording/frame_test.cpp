#include "recording/frame.h"

#include <gtest/gtest.h>

#include <numbers>

namespace swarmsim::recording {
namespace {

TEST(Quantise, KeepsPositionToATenthOfAMillimetre) {
  const RobotState s = quantise({1.23456, -0.5, 0.02}, Eigen::Quaterniond::Identity());
  EXPECT_NEAR(s.position().x(), 1.23456, 0.5e-4);
  EXPECT_NEAR(s.position().y(), -0.5, 0.5e-4);
  EXPECT_NEAR(s.position().z(), 0.02, 0.5e-4);
}

TEST(Quantise, KeepsOrientationIncludingNegativeAngles) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()));
  const RobotState s = quantise({0, 0, 0}, q);
  EXPECT_LT(s.orientation().angularDistance(q.cast<float>()), 2e-4);
}

TEST(Quantise, IsStableOnceQuantised) {
  // A frame captured live and one read back must render identically.
  const RobotState s = quantise({0.3, 0.7, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(
                                                   1.0, Eigen::Vector3d::UnitZ())));
  const RobotState again = quantise(s.position().cast<double>(), s.orientation().cast<double>());
  EXPECT_EQ(s, again);
}

TEST(QuantisePlanar, AgreesWithTheGeneralCaseForALevelBody) {
  for (const double yaw : {0.0, 1.0, -2.5, 3.1}) {
    const RobotState planar = quantisePlanar(0.5, -1.25, yaw);
    const RobotState general = quantise(
        {0.5, -1.25, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    EXPECT_EQ(planar, general) << yaw;
  }
}

}  // namespace
}  // namespace swarmsim::recording
