#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "roboflow/scenario/scenario.h"

namespace roboflow::scenario {
namespace {

constexpr std::string_view kText =
    "roboflow_scenario: 1\n"
    "name: r\n"
    "seed: 5\n"
    "world:\n"
    "  furniture:\n"
    "    - {type: table, name: table_1, pos: [0.75, 0.0], size: [0.6, 1.2, 0.74]}\n"
    "  objects:\n"
    "    - {type: block, name: b1, surface: table_1, at: [-0.1, 0.05], yaw: 0.3, size: [0.05, 0.05, 0.05]}\n"
    "    - {type: block, name: b2, surface: table_1, at: [0.1, 0.1], size: [0.05, 0.05, 0.05]}\n"
    "    - {type: cup, name: c1, pos: [2.0, 1.0, 0.0], radius: 0.04, height: 0.1}\n"
    "events:\n"
    "  - {at_time: 3, place: {type: block, name: late, surface: table_1, size: [0.05, 0.05, 0.05]}}\n"
    "randomize:\n"
    "  b1: {at: [0.05, 0.04], yaw: 0.5}\n"
    "  c1: {at: [0.2, 0.1]}\n"
    "  late: {yaw: 1.0}\n";

Scenario Load(std::string_view text) {
  ScenarioLoadResult result = ParseScenario(text, "r.scenario.yaml");
  EXPECT_FALSE(result.diagnostics.has_errors()) << result.diagnostics.FormatAll();
  return *result.scenario;
}

const Object& ObjectNamed(const Scenario& scenario, std::string_view name) {
  const Object* object = FindObject(scenario, name);
  if (object != nullptr) return *object;
  for (const Event& event : scenario.events) {
    const auto& placed = std::get<Object>(std::get<PlaceAction>(event.action).item);
    if (placed.name == name) return placed;
  }
  throw std::runtime_error("no such object");
}

std::array<double, 2> At(const Object& object) { return std::get<OnSurface>(object.placement).at; }

TEST(ApplyRandomizationTest, SameSeedSameLayoutBitForBit) {
  const Scenario scenario = Load(kText);
  EXPECT_EQ(ToJson(ApplyRandomization(scenario, 7)).dump(), ToJson(ApplyRandomization(scenario, 7)).dump());
  EXPECT_NE(ToJson(ApplyRandomization(scenario, 7)).dump(), ToJson(ApplyRandomization(scenario, 8)).dump());
}

// The scheme exactly as docs/scenarios.md states it, written out again so
// that the documentation and the code cannot drift apart.
std::array<double, 3> DocumentedDraws(std::uint64_t base_seed, std::string_view name,
                                      const std::array<double, 3>& ranges) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64
  for (unsigned char c : name) hash = (hash ^ c) * 0x100000001b3ULL;
  std::uint64_t x = base_seed ^ hash;  // SplitMix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  x ^= x >> 31;
  std::mt19937_64 generator(x);
  std::array<double, 3> draws{};
  for (size_t i = 0; i < 3; ++i) {
    const double unit = static_cast<double>(generator() >> 11) / 9007199254740992.0;  // 2^53
    draws[i] = (2.0 * unit - 1.0) * ranges[i];
  }
  return draws;
}

TEST(ApplyRandomizationTest, FollowsTheDocumentedScheme) {
  const Scenario scenario = Load(kText);
  for (std::uint64_t job_seed : {0ULL, 1ULL, 41ULL}) {
    const Scenario randomized = ApplyRandomization(scenario, job_seed);
    const std::array<double, 3> draws = DocumentedDraws(5 + job_seed, "b1", {0.05, 0.04, 0.5});
    const Object& b1 = ObjectNamed(randomized, "b1");
    EXPECT_EQ(At(b1)[0], -0.1 + draws[0]);
    EXPECT_EQ(At(b1)[1], 0.05 + draws[1]);
    EXPECT_EQ(b1.yaw, 0.3 + draws[2]);
  }
}

TEST(ApplyRandomizationTest, PinnedDraws) {
  // A change of these numbers changes every recorded layout: it must be a
  // deliberate change of the documented scheme.
  const Scenario randomized = ApplyRandomization(Load(kText), 0);
  const Object& b1 = ObjectNamed(randomized, "b1");
  const Object& c1 = ObjectNamed(randomized, "c1");
  const Object& late = ObjectNamed(randomized, "late");
  EXPECT_EQ(At(b1)[0], -0x1.1886e47a98656p-4);
  EXPECT_EQ(At(b1)[1], 0x1.3d9f81afb00ecp-4);
  EXPECT_EQ(b1.yaw, -0x1.07cb65326c896p-3);
  EXPECT_EQ(std::get<AtPosition>(c1.placement).pos[0], 0x1.dd6bd306dcdfep+0);
  EXPECT_EQ(std::get<AtPosition>(c1.placement).pos[1], 0x1.ec9b783a5afa8p-1);
  EXPECT_EQ(std::get<AtPosition>(c1.placement).pos[2], 0.0);
  EXPECT_EQ(c1.yaw, 0.0);                                  // no yaw range
  EXPECT_EQ(At(late), (std::array<double, 2>{0.0, 0.0}));  // no at range
  EXPECT_EQ(late.yaw, -0x1.3d785cbf448cp-1);
}

TEST(ApplyRandomizationTest, DrawsStayWithinRangeAndCoverIt) {
  const Scenario scenario = Load(kText);
  double low = 0.0;
  double high = 0.0;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const Scenario randomized = ApplyRandomization(scenario, seed);
    const Object& b1 = *FindObject(randomized, "b1");
    const double dx = At(b1)[0] + 0.1;
    const double dy = At(b1)[1] - 0.05;
    const double dyaw = b1.yaw - 0.3;
    EXPECT_LE(std::abs(dx), 0.05);
    EXPECT_LE(std::abs(dy), 0.04);
    EXPECT_LE(std::abs(dyaw), 0.5);
    low = std::min(low, dx);
    high = std::max(high, dx);
  }
  // Uniform over ±0.05: 500 draws come within 10% of both ends.
  EXPECT_LT(low, -0.045);
  EXPECT_GT(high, 0.045);
}

TEST(ApplyRandomizationTest, JobSeedAddsToScenarioSeed) {
  Scenario seed_five = Load(kText);
  Scenario seed_zero = seed_five;
  seed_zero.seed = 0;
  EXPECT_EQ(ToJson(ApplyRandomization(seed_five, 2))["world"],
            ToJson(ApplyRandomization(seed_zero, 7))["world"]);
}

TEST(ApplyRandomizationTest, AddingAnEntryLeavesOthersDrawsAlone) {
  const Scenario scenario = Load(kText);
  Scenario more = scenario;
  more.randomize.insert(more.randomize.begin(), Randomization{"b2", {0.05, 0.05}, 0.2, {}});
  for (std::uint64_t seed : {0ULL, 3ULL, 9ULL}) {
    const Scenario a = ApplyRandomization(scenario, seed);
    const Scenario b = ApplyRandomization(more, seed);
    EXPECT_EQ(At(*FindObject(a, "b1")), At(*FindObject(b, "b1")));
    EXPECT_EQ(FindObject(a, "b1")->yaw, FindObject(b, "b1")->yaw);
    EXPECT_EQ(At(*FindObject(a, "b2")), (std::array<double, 2>{0.1, 0.1}));
    EXPECT_NE(At(*FindObject(b, "b2")), (std::array<double, 2>{0.1, 0.1}));
  }
}

TEST(ApplyRandomizationTest, ResultIsConcreteAndLeavesInputUntouched) {
  const Scenario scenario = Load(kText);
  const Scenario randomized = ApplyRandomization(scenario, 4);
  EXPECT_TRUE(randomized.randomize.empty());
  EXPECT_EQ(scenario.randomize.size(), 3u);
  EXPECT_EQ(At(*FindObject(scenario, "b1")), (std::array<double, 2>{-0.1, 0.05}));
  // Unrandomized objects are unchanged.
  EXPECT_EQ(ToJson(randomized)["world"]["objects"][1], ToJson(scenario)["world"]["objects"][1]);
}

}  // namespace
}  // namespace roboflow::scenario
