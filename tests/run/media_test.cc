// Trace pictures read the world and change nothing the run depends on
// (issue 16, docs/determinism.md): two worlds of the same scenario, one of
// them pictured (stills at the start and after each transition, video frames
// while it steps), hold the same bytes in every mjData array after the same
// procedures, and perceive the same. Perceiving is itself repeatable: the
// same state perceived again, after other frames and pictures, gives the same
// frame and result.

#include "roboflow/run/media.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "roboflow/procedures/sim_world.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/test_support/data_bytes.h"
#include "roboflow/world/compose.h"
#include "run_files.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
using procedures::ActionLibrary;
using procedures::PerceptionResult;
using procedures::SimOptions;
using procedures::SimWorld;
using test_support::DataBytes;

const fs::path kScenarios = fs::path(ROBOFLOW_SOURCE_DIR) / "scenarios" / "blocks_in_box";

struct Composed {
  scenario::Scenario scenario;
  world::ComposeResult composed;
  const world::ComposedWorld& world() const { return *composed.world; }
};

Composed OneBlock() {
  scenario::ScenarioLoadResult loaded = scenario::LoadScenario(kScenarios / "one_block.scenario.yaml");
  EXPECT_TRUE(loaded.scenario) << loaded.diagnostics.FormatAll();
  Composed composed;
  composed.scenario = scenario::ApplyRandomization(*loaded.scenario, 0);
  composed.composed = world::ComposeWorld(composed.scenario);
  EXPECT_TRUE(composed.composed.world) << composed.composed.diagnostics.FormatAll();
  return composed;
}

interpreter::TraceRecord Transition(int step, const std::string& node, lang::NodeKind kind,
                                    const interpreter::OperationResult& result, double sim_start,
                                    double sim_end) {
  interpreter::TraceRecord record;
  record.step = step;
  record.graph = "main";
  record.node = node;
  record.kind = kind;
  record.output = result.output;
  record.sim_start = sim_start;
  record.sim_end = sim_end;
  record.details = result.details;
  return record;
}

TEST(TraceMedia, PicturesAndVideoWriteNothingIntoTheWorldTheyShow) {
  const Composed composed = OneBlock();
  ASSERT_TRUE(composed.composed.world);
  const SimOptions sim_options;
  SimWorld quiet(composed.world(), composed.scenario, ActionLibrary{}, sim_options);
  SimWorld pictured(composed.world(), composed.scenario, ActionLibrary{}, sim_options);
  const mjModel& model = *pictured.model();
  const fs::path out = testing::FreshFolder("scratch_media", "pictured");
  MediaOptions options;
  options.images = true;
  options.video = true;
  options.video_interval = 0.25;  // a few frames in the middle of the look
  options.program = "test";
  TraceMedia media(pictured, out, options);

  const DataBytes before_start(model, *pictured.data());
  media.Start();
  EXPECT_EQ(before_start.ChangesIn(*pictured.data()), "");
  media.AttachVideo();

  // A look with video frames drawn while the head moves, then its stills.
  const interpreter::OperationResult look_quiet = quiet.LookAt(0.0, 0.9);
  const interpreter::OperationResult look_pictured = pictured.LookAt(0.0, 0.9);
  EXPECT_EQ(look_pictured.details, look_quiet.details);
  const DataBytes after_look(model, *pictured.data());
  media.Transition(Transition(1, "look", lang::NodeKind::kLookAt, look_pictured, 0.0, *pictured.SimTime()));
  EXPECT_EQ(after_look.ChangesIn(*pictured.data()), "");
  EXPECT_EQ(DataBytes(model, *quiet.data()).ChangesIn(*pictured.data()), "");

  // Perception on the pictured world sees what it sees on the quiet one.
  const PerceptionResult seen_quiet = quiet.robot().Perceive();
  const PerceptionResult seen_pictured = pictured.robot().Perceive();
  EXPECT_EQ(seen_pictured.details, seen_quiet.details);
  EXPECT_EQ(seen_pictured.frame.rgb.pixels, seen_quiet.frame.rgb.pixels);
  EXPECT_EQ(seen_pictured.frame.depth.metres, seen_quiet.frame.depth.metres);
  EXPECT_EQ(seen_quiet.details["objects"].size(), 2u) << seen_quiet.details.dump();
  const DataBytes after_perceiving(model, *pictured.data());
  interpreter::OperationResult perceived;
  perceived.output = "not_found";
  perceived.details = {{"perception", seen_pictured.details}};
  media.Transition(Transition(2, "look_again", lang::NodeKind::kManipulate, perceived, *pictured.SimTime(),
                              *pictured.SimTime()));
  media.Finish();
  EXPECT_EQ(after_perceiving.ChangesIn(*pictured.data()), "");
  EXPECT_TRUE(fs::exists(out / "images" / "contact_sheet.png"));
  EXPECT_TRUE(media.video_file().has_value());

  // The same state perceived again, after a frame, a self-filter mask and
  // pictures of it: the same frame and result as the twin's second look,
  // which had no pictures in between (the sensor model draws new noise for
  // every frame, from the same stream in both).
  const PerceptionResult again = pictured.robot().Perceive();
  const PerceptionResult again_quiet = quiet.robot().Perceive();
  EXPECT_EQ(again.details, again_quiet.details);
  EXPECT_EQ(again.frame.rgb.pixels, again_quiet.frame.rgb.pixels);
  EXPECT_EQ(again.frame.depth.metres, again_quiet.frame.depth.metres);
  EXPECT_EQ(again.details["objects"].size(), seen_pictured.details["objects"].size());
  // With the exact sensor, the second look is the first one, bit for bit.
  SimOptions exact_options;
  exact_options.robot.sensor = perception::SensorModel::kIdeal;
  SimWorld exact(composed.world(), composed.scenario, ActionLibrary{}, exact_options);
  exact.LookAt(0.0, 0.9);
  const PerceptionResult exact_first = exact.robot().Perceive();
  const PerceptionResult exact_again = exact.robot().Perceive();
  EXPECT_EQ(exact_again.details, exact_first.details);
  EXPECT_EQ(exact_again.frame.rgb.pixels, exact_first.frame.rgb.pixels);
  EXPECT_EQ(exact_again.frame.depth.metres, exact_first.frame.depth.metres);
}

}  // namespace
}  // namespace roboflow::run
