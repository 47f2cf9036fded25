#include "roboflow/control/ik.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "roboflow/core/random.h"

namespace roboflow::control {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, kArmDofs>;
using JointVector = Eigen::Matrix<double, kArmDofs, 1>;

// The rotation vector (axis * angle, world frame) taking `current` to `target`.
Eigen::Vector3d RotationError(const Eigen::Quaterniond& target, const Eigen::Quaterniond& current) {
  Eigen::Quaterniond delta = target * current.conjugate();
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();  // the short way round
  const Eigen::AngleAxisd angle_axis(delta.normalized());
  return angle_axis.axis() * angle_axis.angle();
}

// Continuous joints: the angle equal to q modulo 2 pi nearest `reference`.
double NearestTurn(double q, double reference) {
  return reference + std::remainder(q - reference, 2.0 * std::numbers::pi);
}

}  // namespace

struct IkSolver::Attempt {
  ArmJoints q{};
  double position_error = 0.0;
  double orientation_error = 0.0;
  int iterations = 0;
};

IkSolver::IkSolver(const mjModel* model, ArmLayout arm, IkOptions options)
    : model_(model),
      arm_(std::move(arm)),
      options_(options),
      scratch_(core::MakeData(model)),
      jacp_(static_cast<size_t>(3 * model->nv)),
      jacr_(static_cast<size_t>(3 * model->nv)) {
  const int yaw = mj_name2id(model, mjOBJ_JOINT, "base_yaw");
  base_body_ = yaw >= 0 ? model->jnt_bodyid[yaw] : 0;
}

void IkSolver::LoadReference(const mjData* reference) {
  mju_copy(scratch_->qpos, reference->qpos, model_->nq);
  if (model_->nmocap > 0) {
    mju_copy(scratch_->mocap_pos, reference->mocap_pos, 3 * model_->nmocap);
    mju_copy(scratch_->mocap_quat, reference->mocap_quat, 4 * model_->nmocap);
  }
}

void IkSolver::SetArm(const ArmJoints& q) {
  for (size_t i = 0; i < q.size(); ++i) scratch_->qpos[arm_.joints[i].qpos] = q[i];
  // mj_jacSite needs cdof and subtree_com (mj_comPos) on top of the poses.
  mj_kinematics(model_, scratch_.get());
  mj_comPos(model_, scratch_.get());
}

Pose IkSolver::ForwardKinematics(const mjData* reference, const ArmJoints& joints) {
  LoadReference(reference);
  SetArm(joints);
  return SitePose(scratch_.get(), arm_.tool_site);
}

Pose IkSolver::BasePose(const mjData* reference) {
  LoadReference(reference);
  mj_kinematics(model_, scratch_.get());
  return BodyPose(scratch_.get(), base_body_);
}

ArmJoints IkSolver::RandomConfiguration(std::mt19937_64& rng) const {
  ArmJoints q{};
  for (size_t i = 0; i < q.size(); ++i) {
    const JointInfo& joint = arm_.joints[i];
    // The project's own uniform draw: the same sequence with every
    // standard library.
    const double u = core::UniformUnit(rng);
    if (joint.limited) {
      const double lower = joint.lower + options_.limit_margin;
      const double upper = joint.upper - options_.limit_margin;
      q[i] = lower + u * (upper - lower);
    } else {
      q[i] = (2.0 * u - 1.0) * std::numbers::pi;
    }
  }
  return q;
}

IkSolver::Attempt IkSolver::Descend(const Pose& X_WTool, ArmJoints q) {
  const double weight = options_.orientation_weight;
  auto clamp_inside = [&](size_t i, double value) {
    const JointInfo& joint = arm_.joints[i];
    if (!joint.limited) return value;
    return std::clamp(value, joint.lower + options_.limit_margin, joint.upper - options_.limit_margin);
  };
  for (size_t i = 0; i < q.size(); ++i) q[i] = clamp_inside(i, q[i]);

  // Evaluates the error at q; fills J when asked.
  auto evaluate = [&](const ArmJoints& at, Vector6& error, Jacobian* jacobian) {
    SetArm(at);
    const Pose X_WCurrent = SitePose(scratch_.get(), arm_.tool_site);
    error.head<3>() = X_WTool.p - X_WCurrent.p;
    error.tail<3>() = weight * RotationError(X_WTool.q, X_WCurrent.q);
    if (jacobian != nullptr) {
      mj_jacSite(model_, scratch_.get(), jacp_.data(), jacr_.data(), arm_.tool_site);
      for (int c = 0; c < kArmDofs; ++c) {
        const int dof = arm_.joints[static_cast<size_t>(c)].dof;
        for (int r = 0; r < 3; ++r) {
          (*jacobian)(r, c) = jacp_[static_cast<size_t>(r * model_->nv + dof)];
          (*jacobian)(r + 3, c) = weight * jacr_[static_cast<size_t>(r * model_->nv + dof)];
        }
      }
    }
  };
  auto measure = [&](const Vector6& error, Attempt& attempt) {
    attempt.position_error = error.head<3>().norm();
    attempt.orientation_error = error.tail<3>().norm() / weight;
  };

  Attempt attempt;
  attempt.q = q;
  Vector6 error;
  Jacobian jacobian;
  evaluate(q, error, &jacobian);
  measure(error, attempt);
  double damping = options_.damping;
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    if (attempt.position_error < options_.converged_position &&
        attempt.orientation_error < options_.converged_orientation) {
      break;
    }
    ++attempt.iterations;
    // Joints pressed against a limit by the step drop out of it, and the step
    // is solved again for the others: plain clamping would waste the step.
    std::array<bool, kArmDofs> pinned{};
    JointVector step = JointVector::Zero();
    for (int pass = 0; pass <= kArmDofs; ++pass) {
      Jacobian free_jacobian = jacobian;
      for (int c = 0; c < kArmDofs; ++c) {
        if (pinned[static_cast<size_t>(c)]) free_jacobian.col(c).setZero();
      }
      const Eigen::Matrix<double, 6, 6> normal =
          free_jacobian * free_jacobian.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
      step = free_jacobian.transpose() * normal.ldlt().solve(error);
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > options_.max_step) step *= options_.max_step / largest;
      bool newly_pinned = false;
      for (size_t i = 0; i < q.size(); ++i) {
        const JointInfo& joint = arm_.joints[i];
        if (pinned[i] || !joint.limited) continue;
        const double target = q[i] + step(static_cast<int>(i));
        const bool below = target < joint.lower + options_.limit_margin;
        const bool above = target > joint.upper - options_.limit_margin;
        const bool at_lower = q[i] <= joint.lower + options_.limit_margin + 1e-9;
        const bool at_upper = q[i] >= joint.upper - options_.limit_margin - 1e-9;
        if ((below && at_lower) || (above && at_upper)) {
          pinned[i] = true;
          newly_pinned = true;
        }
      }
      if (!newly_pinned) break;
    }
    ArmJoints candidate = q;
    for (size_t i = 0; i < q.size(); ++i) {
      if (!pinned[i]) candidate[i] = clamp_inside(i, q[i] + step(static_cast<int>(i)));
    }
    Vector6 candidate_error;
    Jacobian candidate_jacobian;
    evaluate(candidate, candidate_error, &candidate_jacobian);
    if (candidate_error.squaredNorm() < error.squaredNorm()) {
      // Levenberg-Marquardt: trust the linearisation more after a good step.
      q = candidate;
      error = candidate_error;
      jacobian = candidate_jacobian;
      damping = std::max(options_.damping * 1e-2, damping * 0.5);
      attempt.q = q;
      measure(error, attempt);
    } else {
      damping *= 10.0;
      if (damping > 1e3) break;  // stuck in a local minimum: a restart will do better
      evaluate(q, error, &jacobian);
    }
  }
  return attempt;
}

IkResult IkSolver::SolveWorld(const mjData* reference, const Pose& X_WTool_in,
                              const std::optional<ArmJoints>& seed, std::mt19937_64& rng) {
  IkResult result;
  const ArmJoints start = seed ? *seed : ReadArmJoints(reference, arm_);
  const bool finite_start =
      std::all_of(start.begin(), start.end(), [](double q) { return std::isfinite(q); });
  if (!X_WTool_in.p.allFinite() || !X_WTool_in.q.coeffs().allFinite() || X_WTool_in.q.norm() < 1e-9 ||
      !finite_start) {
    // Not a pose (or not a seed): nothing is reachable, and no NaN may reach
    // the servos through a "solution".
    result.joints = ReadArmJoints(reference, arm_);
    result.position_error = std::numeric_limits<double>::infinity();
    result.orientation_error = std::numeric_limits<double>::infinity();
    result.within_limits = true;
    return result;
  }
  Pose X_WTool = X_WTool_in;
  X_WTool.q.normalize();
  LoadReference(reference);

  double best_score = std::numeric_limits<double>::infinity();
  for (int attempt_index = 0; attempt_index < options_.max_attempts; ++attempt_index) {
    const ArmJoints initial = attempt_index == 0 ? start : RandomConfiguration(rng);
    Attempt attempt = Descend(X_WTool, initial);
    result.iterations += attempt.iterations;
    result.attempts = attempt_index + 1;
    for (size_t i = 0; i < attempt.q.size(); ++i) {
      if (!arm_.joints[i].limited) attempt.q[i] = NearestTurn(attempt.q[i], start[i]);
    }
    bool within_limits = true;
    for (size_t i = 0; i < attempt.q.size(); ++i)
      within_limits = within_limits && arm_.joints[i].Within(attempt.q[i]);
    const bool success = within_limits && attempt.position_error <= options_.position_tolerance &&
                         attempt.orientation_error <= options_.orientation_tolerance;
    const double score = attempt.position_error + options_.orientation_weight * attempt.orientation_error;
    if (success || score < best_score) {
      best_score = score;
      result.joints = attempt.q;
      result.position_error = attempt.position_error;
      result.orientation_error = attempt.orientation_error;
      result.within_limits = within_limits;
      result.success = success;
    }
    if (success) break;
  }
  return result;
}

IkResult IkSolver::SolveInBase(const mjData* reference, const Pose& X_BaseTool,
                               const std::optional<ArmJoints>& seed, std::mt19937_64& rng) {
  const Pose X_WBase = BasePose(reference);
  return SolveWorld(reference, X_WBase * X_BaseTool, seed, rng);
}

ReachabilityReport CheckReachability(IkSolver& solver, const mjData* reference,
                                     std::span<const ReachTarget> targets, std::mt19937_64& rng) {
  ReachabilityReport report;
  report.all_reachable = true;
  std::optional<ArmJoints> previous;
  for (size_t i = 0; i < targets.size(); ++i) {
    const ReachTarget& target = targets[i];
    const std::optional<ArmJoints> seed = target.seed ? target.seed : previous;
    IkResult result = solver.SolveInBase(reference, target.X_BaseTool, seed, rng);
    if (!result.success && report.all_reachable) {
      report.all_reachable = false;
      report.first_unreachable = static_cast<int>(i);
    }
    previous = result.joints;
    report.steps.push_back(result);
  }
  return report;
}

}  // namespace roboflow::control
