#include "rampart/common/geometry.hpp"

#include <gtest/gtest.h>

#include "rampart/common/units.hpp"

namespace rampart {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), -kPi);
  EXPECT_NEAR(WrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(-5 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(WrapAngle(20 * kPi + 0.1), 0.1, 1e-9);
}

TEST(AngleDifference, TakesTheShorterWay) {
  EXPECT_NEAR(AngleDifference(DegToRad(170), DegToRad(-170)), DegToRad(-20), 1e-12);
  EXPECT_NEAR(AngleDifference(DegToRad(-170), DegToRad(170)), DegToRad(20), 1e-12);
}

TEST(Pose2, ComposesAndInverts) {
  const Pose2 a(1.0, 2.0, kPi / 2);
  const Pose2 b(0.5, 0.0, kPi / 4);
  const Pose2 ab = a * b;
  // b's origin lies 0.5 m along a's heading (+y)
  EXPECT_NEAR(ab.x(), 1.0, 1e-12);
  EXPECT_NEAR(ab.y(), 2.5, 1e-12);
  EXPECT_NEAR(ab.yaw(), 3 * kPi / 4, 1e-12);
  EXPECT_TRUE(IsApprox(a * a.Inverse(), Pose2()));
  EXPECT_TRUE(IsApprox(a.Inverse() * a, Pose2()));
  const Position2 p(3.0, -1.0);
  EXPECT_TRUE((a.ToBody(a * p) - p).norm() < 1e-12);
}

TEST(Pose2, InterpolatesAlongTheShorterArc) {
  const Pose2 a(0, 0, DegToRad(170));
  const Pose2 b(2, 0, DegToRad(-170));
  const Pose2 mid = Interpolate(a, b, 0.5);
  EXPECT_NEAR(mid.x(), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.yaw()), kPi, 1e-9);
}

TEST(Units, LiteralsAreSi) {
  using namespace rampart::literals;
  EXPECT_DOUBLE_EQ(80_mm, 0.08);
  EXPECT_DOUBLE_EQ(16_cm, 0.16);
  EXPECT_DOUBLE_EQ(45_deg, kPi / 4);
  EXPECT_DOUBLE_EQ(RadToDeg(kPi), 180.0);
}

}  // namespace
}  // namespace rampart
