#include "roboflow/control/arm_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "roboflow/control/model_query.h"

namespace roboflow::control {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr unsigned char kNone = 0, kLink = 1, kHand = 2, kFurniture = 3, kRobotBody = 4;
// A jointed part of the furniture (a drawer on its slide): an obstacle for
// the arm's links like the furniture, but the hand may touch it, because
// pushing and pulling it is what a hand does with it. The goal of a push
// that shuts a drawer lies inside the drawer as it stands: with the part an
// obstacle for the hand, the push could never be planned. The arm's contact
// sensing judges such contacts (a drawer that does not give stops the hand).
constexpr unsigned char kPart = 5;
// The hand is handling a part when it is this close to it at the start of a
// move: a drawer pushed along coasts a few millimetres ahead of the hand
// when the hand stops.
constexpr double kPartHandlingDistance = 0.01;  // m

// Whether `body` or one of its ancestors has a free joint (or is mocap):
// a movable object and what it carries.
// A body on a hinge or slide joint (not the robot's: the caller knows those).
bool Articulated(const mjModel* model, int body) {
  for (int b = body; b > 0; b = model->body_parentid[b]) {
    for (int j = model->body_jntadr[b]; j >= 0 && j < model->body_jntadr[b] + model->body_jntnum[b]; ++j) {
      if (model->jnt_type[j] == mjJNT_SLIDE || model->jnt_type[j] == mjJNT_HINGE) return true;
    }
  }
  return false;
}

bool Movable(const mjModel* model, int body) {
  for (int b = body; b > 0; b = model->body_parentid[b]) {
    if (model->body_mocapid[b] >= 0) return true;
    for (int j = model->body_jntadr[b]; j >= 0 && j < model->body_jntadr[b] + model->body_jntnum[b]; ++j) {
      if (model->jnt_type[j] == mjJNT_FREE) return true;
    }
  }
  return false;
}

double LargestChange(const ArmJoints& a, const ArmJoints& b) {
  double largest = 0.0;
  for (size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
  return largest;
}

ArmJoints Lerp(const ArmJoints& a, const ArmJoints& b, double t) {
  ArmJoints q{};
  for (size_t i = 0; i < q.size(); ++i) q[i] = a[i] + (b[i] - a[i]) * t;
  return q;
}

ArmJoints ToJoints(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  ArmJoints q{};
  for (size_t i = 0; i < q.size(); ++i) q[i] = values[i];
  return q;
}

// OMPL's uniform sampler with a generator of its own: ompl::RNG's seed is
// process-global and can be set once only, so every planner would draw a
// different sequence; a local seed makes each plan start from the same one.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// Edges are checked exactly like the straight path: every `resolution` rad
// of the largest joint change (OMPL's default validator steps by a fraction
// of the space's L2 extent instead).
class SegmentValidator : public ob::MotionValidator {
 public:
  // `first_collision(a, b)`: the fraction of a -> b at the first colliding
  // check, or a value above 1 when the segment is free (a is known valid).
  SegmentValidator(ob::SpaceInformation* si, std::function<double(const ArmJoints&, const ArmJoints&)> first)
      : ob::MotionValidator(si), first_collision_(std::move(first)) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool free = first_collision_(ToJoints(s1), ToJoints(s2)) > 1.0;
    (free ? valid_ : invalid_)++;
    return free;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const ArmJoints a = ToJoints(s1), b = ToJoints(s2);
    const double hit = first_collision_(a, b);
    if (hit > 1.0) {
      valid_++;
      return true;
    }
    // The last checked configuration before the hit.
    const int samples = std::max(1, static_cast<int>(std::ceil(LargestChange(a, b) / resolution_)));
    const double before = std::max(0.0, hit - 1.0 / samples);
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, before, last_valid.first);
    last_valid.second = before;
    invalid_++;
    return false;
  }

  void set_resolution(double resolution) { resolution_ = resolution; }

 private:
  std::function<double(const ArmJoints&, const ArmJoints&)> first_collision_;
  double resolution_ = 0.02;
};

}  // namespace

std::string_view PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kStraight:
      return "straight";
    case PlanStatus::kPlanned:
      return "planned";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kGoalInCollision:
      return "goal_in_collision";
    case PlanStatus::kNoPath:
      return "no_path";
  }
  return "straight";
}

std::string DescribeCollision(const ArmCollision& collision) {
  if (collision.distance < 0.0) {
    return fmt::format("{} penetrates {} by {:.3f} m", collision.link, collision.other, -collision.distance);
  }
  return fmt::format("{} is {:.3f} m from {}", collision.link, collision.distance, collision.other);
}

ArmPlanner::ArmPlanner(const mjModel* model, ArmLayout arm, PlannerOptions options)
    : arm_(std::move(arm)), options_(options) {
  if (!(options_.resolution > 0.0) || !(options_.link_clearance >= 0.0) ||
      !(options_.hand_clearance >= -0.005) || !(options_.self_clearance >= 0.0) ||
      options_.max_iterations < 1 || !(options_.range > 0.0)) {
    throw std::invalid_argument(
        "planner options: resolution and range must be > 0, link and self clearances >= 0, the hand's >= "
        "-0.005 m, max_iterations >= 1");
  }
  // OMPL reports its progress at "info" level on stdout; only errors matter
  // here (the plan's outcome is in the move's report).
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  model_.reset(mj_copyModel(nullptr, model));
  if (!model_) throw core::MujocoError("could not copy the model for the arm planner");
  mjModel* m = model_.get();
  // Room for every contact the filtered pairs can make: an overflow would be
  // a MuJoCo warning, and the closest contact could be the one dropped.
  m->nconmax = std::max(m->nconmax, 2000);
  const int arm_root = m->jnt_bodyid[arm_.joints[0].joint];
  const int robot_root = m->body_rootid[arm_root];
  const Arm other_arm = arm_.arm == Arm::kRight ? Arm::kLeft : Arm::kRight;
  const int other_arm_root =
      mj_name2id(m, mjOBJ_BODY, (std::string(ArmPrefix(other_arm)) + "shoulder_pan_link").c_str());
  kind_.assign(static_cast<size_t>(m->ngeom), kNone);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const bool collidable = m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0;
    const bool robot = robot_root != 0 && m->body_rootid[body] == robot_root;
    unsigned char kind = kNone;
    if (collidable) {
      if (InSubtreeOf(m, body, arm_.tool_body)) {
        kind = kHand;
      } else if (InSubtreeOf(m, body, arm_root)) {
        kind = kLink;
      } else if (robot) {
        // The other arm is not an obstacle: its servos give way when this
        // arm's hand brushes it (the default suite's five_blocks pushes the
        // untucked left gripper aside to reach a block), and moving it out of
        // the way is not planned here. The trunk, head and base are rigid.
        kind = other_arm_root > 0 && InSubtreeOf(m, body, other_arm_root) ? kNone : kRobotBody;
      } else if (!Movable(m, body)) {
        kind = Articulated(m, body) ? kPart : kFurniture;
      }
    }
    kind_[static_cast<size_t>(g)] = kind;
    // Only (arm geom, obstacle) pairs collide in the copy: arm geoms have
    // type bit 1 and no affinity, obstacles affinity 1 and no type.
    const bool arm_geom = kind == kLink || kind == kHand;
    const bool obstacle = kind == kFurniture || kind == kRobotBody || kind == kPart;
    m->geom_contype[g] = arm_geom ? 1 : 0;
    m->geom_conaffinity[g] = obstacle ? 1 : 0;
    // MuJoCo reports a pair once it is closer than the larger of the two
    // margins: the arm's geoms carry the clearance, the obstacles none.
    m->geom_margin[g] = kind == kLink   ? options_.link_clearance
                        : kind == kHand ? std::max(0.0, options_.hand_clearance)
                        : kind == kPart ? kPartHandlingDistance
                                        : 0.0;
    m->geom_gap[g] = 0.0;
    if (arm_geom) arm_geoms_.push_back(g);
    // Every geom of a movable body can stand in for a perceived box.
    if (!robot && Movable(m, body)) proxy_geoms_.push_back(g);
  }
  // The robot knows its own joints, odometry and the furniture's joints
  // (hinges and slides); free bodies' positions are not its knowledge.
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)
      copied_qpos_.push_back(m->jnt_qposadr[j]);
  }
  // The copy only places bodies and finds contacts (mj_kinematics,
  // mj_collision), never makes constraint rows: with room for one (a step
  // would raise MuJoCo's warning) its mjData has no njmax x njmax arrays,
  // which mj_makeData would zero, and so make resident, at the first plan of
  // a run (82 MB for a moment in a four-cup scene; core/data_pages.h).
  m->njmax = 1;
  scratch_ = core::MakeData(m);
}

ArmPlanner::~ArmPlanner() = default;

size_t ArmPlanner::SetObstacles(std::span<const BoxObstacle> obstacles) {
  mjModel* m = model_.get();
  proxies_.clear();
  for (size_t k = 0; k < obstacles.size() && k < proxy_geoms_.size(); ++k) {
    const BoxObstacle& obstacle = obstacles[k];
    Proxy proxy;
    proxy.geom = proxy_geoms_[k];
    proxy.name = obstacle.name;
    proxy.hand_may_touch = obstacle.hand_may_touch;
    const int g = proxy.geom;
    // A box of the perceived size (its pose is written per check: the
    // kinematics put the body where the simulation has it).
    m->geom_type[g] = mjGEOM_BOX;
    for (int i = 0; i < 3; ++i) m->geom_size[3 * g + i] = std::max(1e-4, obstacle.half_extents[i]);
    m->geom_rbound[g] = obstacle.half_extents.norm();
    m->geom_margin[g] = 0.0;
    const Eigen::Matrix3d R = obstacle.X_WO.q.normalized().toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
      proxy.xpos[static_cast<size_t>(i)] = obstacle.X_WO.p[i];
      for (int j = 0; j < 3; ++j) proxy.xmat[static_cast<size_t>(3 * i + j)] = R(i, j);
    }
    proxies_.push_back(std::move(proxy));
  }
  return proxies_.size();
}

void ArmPlanner::LoadReference(const mjData* reference) {
  for (int address : copied_qpos_) scratch_->qpos[address] = reference->qpos[address];
}

ArmJoints ArmPlanner::Unwrap(const ArmJoints& start, const ArmJoints& goal) const {
  ArmJoints q{};
  for (size_t i = 0; i < q.size(); ++i) {
    const JointInfo& joint = arm_.joints[i];
    q[i] = joint.limited ? joint.Clamp(goal[i])
                         : start[i] + std::remainder(goal[i] - start[i], 2.0 * std::numbers::pi);
  }
  return q;
}

std::optional<ArmCollision> ArmPlanner::CollisionAtLoaded(const ArmJoints& joints) {
  const mjModel* m = model_.get();
  mjData* d = scratch_.get();
  for (size_t i = 0; i < joints.size(); ++i) d->qpos[arm_.joints[i].qpos] = joints[i];
  mj_kinematics(m, d);
  mj_collision(m, d);
  ++checked_;
  std::optional<ArmCollision> closest;
  int closest_arm = -1, closest_other = -1;
  for (int c = 0; c < (proxies_only_ ? 0 : d->ncon); ++c) {
    const mjContact& contact = d->contact[c];
    const unsigned char k1 = kind_[static_cast<size_t>(contact.geom1)];
    const unsigned char k2 = kind_[static_cast<size_t>(contact.geom2)];
    const bool first_is_arm = k1 == kLink || k1 == kHand;
    const int arm_geom = first_is_arm ? contact.geom1 : contact.geom2;
    const int other = first_is_arm ? contact.geom2 : contact.geom1;
    const unsigned char arm_kind = first_is_arm ? k1 : k2;
    const unsigned char other_kind = first_is_arm ? k2 : k1;
    if (other_kind != kFurniture && other_kind != kRobotBody && other_kind != kPart) continue;
    if (other_kind == kPart && arm_kind == kHand) continue;
    if (other_kind == kPart && std::find(ignored_part_bodies_.begin(), ignored_part_bodies_.end(),
                                         m->geom_bodyid[other]) != ignored_part_bodies_.end())
      continue;
    const double clearance = other_kind == kRobotBody ? options_.self_clearance
                             : arm_kind == kHand      ? options_.hand_clearance
                                                      : options_.link_clearance;
    if (contact.dist >= clearance) continue;
    if (!closest || contact.dist < closest->distance) {
      closest = ArmCollision{"", "", contact.dist};
      closest_arm = arm_geom;
      closest_other = other;
    }
  }
  // The perceived boxes, against each of the arm's geoms near enough.
  const Proxy* closest_proxy = nullptr;
  for (const Proxy& proxy : proxies_) {
    if (!proxy.active) continue;
    const int g = proxy.geom;
    std::copy(proxy.xpos.begin(), proxy.xpos.end(), d->geom_xpos + 3 * g);
    std::copy(proxy.xmat.begin(), proxy.xmat.end(), d->geom_xmat + 9 * g);
    for (int a : arm_geoms_) {
      const bool hand = kind_[static_cast<size_t>(a)] == kHand;
      if (hand && proxy.hand_may_touch) continue;
      const double clearance = hand ? options_.hand_clearance : options_.link_clearance;
      const double centres = mju_dist3(d->geom_xpos + 3 * a, d->geom_xpos + 3 * g);
      if (centres > m->geom_rbound[a] + m->geom_rbound[g] + clearance) continue;
      // MuJoCo's pair functions expect the lower geom type first.
      const int type = m->geom_type[a];
      const bool arm_first = type <= mjGEOM_BOX;
      mjfCollision collide =
          arm_first ? mjCOLLISIONFUNC[type][mjGEOM_BOX] : mjCOLLISIONFUNC[mjGEOM_BOX][type];
      if (collide == nullptr) continue;
      mjContact contacts[mjMAXCONPAIR];
      const double margin = std::max(0.0, clearance);
      const int n = arm_first ? collide(m, d, contacts, a, g, margin) : collide(m, d, contacts, g, a, margin);
      for (int c = 0; c < n; ++c) {
        if (contacts[c].dist >= clearance) continue;
        if (!closest || contacts[c].dist < closest->distance) {
          closest = ArmCollision{"", "", contacts[c].dist};
          closest_arm = a;
          closest_proxy = &proxy;
        }
      }
    }
  }
  if (closest) {
    const char* link = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[closest_arm]);
    closest->link = link != nullptr ? link : fmt::format("body {}", m->geom_bodyid[closest_arm]);
    closest->other = closest_proxy != nullptr ? closest_proxy->name : GeomOwnerName(m, closest_other);
  }
  return closest;
}

std::optional<ArmCollision> ArmPlanner::CollisionAt(const mjData* reference, const ArmJoints& joints) {
  LoadReference(reference);
  return CollisionAtLoaded(joints);
}

std::optional<ArmCollision> ArmPlanner::CheckSegmentLoaded(const ArmJoints& a, const ArmJoints& b,
                                                           bool include_start, double* at_fraction) {
  const int samples = std::max(1, static_cast<int>(std::ceil(LargestChange(a, b) / options_.resolution)));
  for (int k = include_start ? 0 : 1; k <= samples; ++k) {
    const double t = static_cast<double>(k) / samples;
    if (std::optional<ArmCollision> hit = CollisionAtLoaded(Lerp(a, b, t))) {
      if (at_fraction != nullptr) *at_fraction = t;
      return hit;
    }
  }
  return std::nullopt;
}

std::optional<ArmCollision> ArmPlanner::CheckPath(const mjData* reference,
                                                  std::span<const ArmJoints> waypoints, double* at) {
  LoadReference(reference);
  if (waypoints.empty()) return std::nullopt;
  if (waypoints.size() == 1) {
    if (at != nullptr) *at = 0.0;
    return CollisionAtLoaded(waypoints[0]);
  }
  for (size_t i = 0; i + 1 < waypoints.size(); ++i) {
    double t = 0.0;
    if (std::optional<ArmCollision> hit = CheckSegmentLoaded(waypoints[i], waypoints[i + 1], i == 0, &t)) {
      if (at != nullptr) *at = (static_cast<double>(i) + t) / static_cast<double>(waypoints.size() - 1);
      return hit;
    }
  }
  return std::nullopt;
}

ArmPlan ArmPlanner::Plan(const mjData* reference, const ArmJoints& start, const ArmJoints& goal_in) {
  const ArmJoints goal = Unwrap(start, goal_in);
  ArmPlan plan;
  plan.waypoints = {start, goal};
  checked_ = 0;
  LoadReference(reference);
  // Perceived boxes the arm touches already are what it handles (or rests
  // against): left out of this plan. Each is checked alone.
  std::vector<bool> touched(proxies_.size(), false);
  for (Proxy& proxy : proxies_) proxy.active = false;
  proxies_only_ = true;
  for (size_t k = 0; k < proxies_.size(); ++k) {
    proxies_[k].active = true;
    touched[k] = CollisionAtLoaded(start).has_value();
    proxies_[k].active = false;
  }
  proxies_only_ = false;
  for (size_t k = 0; k < proxies_.size(); ++k) {
    proxies_[k].active = !touched[k];
    if (touched[k]) plan.ignored_obstacles.push_back(proxies_[k].name);
  }
  // A drawer the hand touches (within kPartHandlingDistance) at the start
  // is being pushed or pulled: it
  // moves with the hand, so it is left out of this plan (for the links too,
  // which follow the hand into where the drawer stands now).
  ignored_part_bodies_.clear();
  {
    const mjModel* m = model_.get();
    mjData* d = scratch_.get();
    for (size_t i = 0; i < start.size(); ++i) d->qpos[arm_.joints[i].qpos] = start[i];
    mj_kinematics(m, d);
    mj_collision(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& contact = d->contact[c];
      const unsigned char k1 = kind_[static_cast<size_t>(contact.geom1)];
      const unsigned char k2 = kind_[static_cast<size_t>(contact.geom2)];
      const int part = k1 == kPart ? contact.geom1 : k2 == kPart ? contact.geom2 : -1;
      const unsigned char arm_kind = k1 == kPart ? k2 : k1;
      if (part < 0 || arm_kind != kHand || contact.dist >= kPartHandlingDistance) continue;
      const int body = m->geom_bodyid[part];
      if (std::find(ignored_part_bodies_.begin(), ignored_part_bodies_.end(), body) !=
          ignored_part_bodies_.end())
        continue;
      ignored_part_bodies_.push_back(body);
      plan.ignored_obstacles.push_back(GeomOwnerName(m, part));
    }
  }
  if (std::optional<ArmCollision> hit = CollisionAtLoaded(start)) {
    plan.status = PlanStatus::kStartInCollision;
    plan.collision = std::move(hit);
    plan.checked_configurations = checked_;
    return plan;
  }
  if (std::optional<ArmCollision> hit = CollisionAtLoaded(goal)) {
    plan.status = PlanStatus::kGoalInCollision;
    plan.collision = std::move(hit);
    plan.collision_at = 1.0;
    plan.checked_configurations = checked_;
    return plan;
  }
  double at = 0.0;
  plan.collision = CheckSegmentLoaded(start, goal, false, &at);
  plan.collision_at = at;
  if (!plan.collision) {
    plan.status = PlanStatus::kStraight;
    plan.checked_configurations = checked_;
    return plan;
  }

  // RRTConnect in the arm's joint space.
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(kArmDofs));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(kArmDofs));
  for (size_t i = 0; i < kArmDofs; ++i) {
    const JointInfo& joint = arm_.joints[i];
    const double low = std::min(start[i], goal[i]), high = std::max(start[i], goal[i]);
    // Continuous joints: half a turn beyond both ends covers every angle.
    bounds.setLow(static_cast<unsigned int>(i),
                  joint.limited ? std::min(joint.lower, low) : low - std::numbers::pi);
    bounds.setHigh(static_cast<unsigned int>(i),
                   joint.limited ? std::max(joint.upper, high) : high + std::numbers::pi);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = options_.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [this](const ob::State* state) { return !CollisionAtLoaded(ToJoints(state)).has_value(); });
  auto validator =
      std::make_shared<SegmentValidator>(si.get(), [this](const ArmJoints& a, const ArmJoints& b) {
        double t = 2.0;
        return CheckSegmentLoaded(a, b, false, &t) ? t : 2.0;
      });
  validator->set_resolution(options_.resolution);
  si->setMotionValidator(validator);
  si->setup();
  ob::ScopedState<> start_state(space), goal_state(space);
  for (size_t i = 0; i < kArmDofs; ++i) {
    start_state[static_cast<unsigned int>(i)] = start[i];
    goal_state[static_cast<unsigned int>(i)] = goal[i];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start_state, goal_state);
  auto planner = std::make_shared<og::RRTConnect>(si);
  // The default nearest-neighbour structure (GNAT) draws pivots from a
  // generator seeded process-wide; the linear scan draws nothing.
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
  planner->setRange(options_.range);
  planner->setProblemDefinition(problem);
  planner->setup();
  int iterations = 0;
  const int budget = options_.max_iterations;
  const ob::PlannerTerminationCondition budget_spent(
      [&iterations, budget] { return iterations++ >= budget; });
  const ob::PlannerStatus solved = planner->solve(budget_spent);
  plan.iterations = std::min(iterations, budget);
  if (solved != ob::PlannerStatus::EXACT_SOLUTION || !problem->hasExactSolution()) {
    plan.status = PlanStatus::kNoPath;
    plan.checked_configurations = checked_;
    return plan;
  }
  const auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
  std::vector<ArmJoints> raw;
  for (std::size_t k = 0; k < path.getStateCount(); ++k) raw.push_back(ToJoints(path.getState(k)));
  raw.front() = start;
  raw.back() = goal;
  plan.raw_waypoints = raw.size();
  // Greedy shortcut: from each kept waypoint, jump to the farthest one the
  // straight segment reaches without collision. Deterministic (OMPL's
  // simplifier draws random shortcuts from the process-wide generator).
  std::vector<ArmJoints> waypoints = {raw.front()};
  for (size_t i = 0; i + 1 < raw.size();) {
    size_t j = raw.size() - 1;
    while (j > i + 1 && CheckSegmentLoaded(raw[i], raw[j], false, nullptr)) --j;
    waypoints.push_back(raw[j]);
    i = j;
  }
  plan.waypoints = std::move(waypoints);
  plan.status = PlanStatus::kPlanned;
  plan.checked_configurations = checked_;
  return plan;
}

}  // namespace roboflow::control
