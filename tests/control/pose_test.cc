#include "roboflow/control/pose.h"

#include <numbers>

#include <gtest/gtest.h>

namespace roboflow::control {
namespace {

TEST(Pose, ComposesAndInvertsLikeRigidTransforms) {
  const Pose X_AB{Eigen::Vector3d(1, 2, 3),
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))};
  const Pose X_BC{Eigen::Vector3d(-0.5, 0.2, 0),
                  Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()))};
  const Pose X_AC = X_AB * X_BC;
  const Eigen::Vector3d p_C(0.1, 0.2, 0.3);
  EXPECT_TRUE((X_AC * p_C).isApprox(X_AB * (X_BC * p_C), 1e-12));
  const Pose identity = X_AB * X_AB.Inverse();
  EXPECT_LT(identity.p.norm(), 1e-12);
  EXPECT_LT(RotationAngle(identity.q, Eigen::Quaterniond::Identity()), 1e-7);
}

TEST(Pose, ConvertsToAnIsometryAndBack) {
  const Pose X_AB{Eigen::Vector3d(0.4, -0.2, 0.9),
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()))};
  const Eigen::Isometry3d X = ToIsometry(X_AB);
  const Eigen::Vector3d p_B(0.1, -0.3, 0.25);
  EXPECT_TRUE((X * p_B).isApprox(X_AB * p_B, 1e-12));
  const Pose back = ToPose(X);
  EXPECT_TRUE(back.p.isApprox(X_AB.p, 1e-15));
  EXPECT_LT(RotationAngle(back.q, X_AB.q), 1e-7);
  // A quaternion that is not unit length stands for the same rotation.
  Pose scaled = X_AB;
  scaled.q.coeffs() *= 3.0;
  EXPECT_TRUE(ToIsometry(scaled).isApprox(X, 1e-12));
}

TEST(RotationAngle, IsTheAngleBetweenOrientationsWhateverTheQuaternionSign) {
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(RotationAngle(a, b), 0.7, 1e-12);
  Eigen::Quaterniond negated = b;
  negated.coeffs() = -negated.coeffs();
  EXPECT_NEAR(RotationAngle(a, negated), 0.7, 1e-12);
  EXPECT_NEAR(RotationAngle(Eigen::Quaterniond::Identity(), Eigen::Quaterniond(Eigen::AngleAxisd(
                                                                std::numbers::pi, Eigen::Vector3d::UnitX()))),
              std::numbers::pi, 1e-7);
}

}  // namespace
}  // namespace roboflow::control
