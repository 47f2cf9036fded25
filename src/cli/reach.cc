// `roboflow reach SCENARIO [--arm right|left|both] [--height H] [--grid G]
// [--seed N] [--no-collisions] [-o MAP.png] [--size WxH] [--json]`: which parts of
// each surface of the scenario's world an arm can reach with a top and a side
// grasp, with the robot where the scenario puts it (reach/reach.h). Prints a
// summary per surface and arm; draws the map over a plan view of the world. A
// bad scenario prints its diagnostics and exits 3.

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/reach/reach.h"
#include "roboflow/render/image.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/compose.h"

namespace roboflow::cli {
namespace {

using nlohmann::ordered_json;

struct ReachCommandOptions {
  std::string scenario;
  std::string arm = "right";
  double height = reach::ReachOptions{}.height;
  double grid = reach::ReachOptions{}.grid;
  std::uint64_t seed = 0;
  bool no_collisions = false;
  std::string out;
  int width = 960;
  int height_px = 720;
  bool json = false;
};

// To a tenth of a millimetre: what a person reads, and stable in JSON.
double Round(double value) { return std::round(value * 1e4) / 1e4; }

ordered_json SummaryJson(const reach::GraspSummary& summary) {
  ordered_json out = {{"cells", summary.reachable_cells},
                      {"area", Round(summary.area)},
                      {"fraction", Round(summary.fraction)}};
  if (summary.reachable_cells > 0) {
    out["x"] = {Round(summary.x[0]), Round(summary.x[1])};
    out["y"] = {Round(summary.y[0]), Round(summary.y[1])};
    out["distance"] = {Round(summary.distance[0]), Round(summary.distance[1])};
  }
  return out;
}

// One arm's grasps (two per cell) that missed, by why: out of reach or a
// collision (the first one named).
struct Misses {
  int out_of_reach = 0;
  int collides = 0;
  std::string first_collision;
};

Misses CountMisses(const reach::SurfaceReach& surface, int arm_index) {
  Misses misses;
  for (const auto& cell : surface.arms[arm_index].cells) {
    for (const reach::PointReach& point : cell) {
      if (point.verdict == reach::Verdict::kOutOfReach) ++misses.out_of_reach;
      if (point.verdict == reach::Verdict::kCollides) {
        ++misses.collides;
        if (misses.first_collision.empty()) misses.first_collision = point.collision;
      }
    }
  }
  return misses;
}

std::string CellWord(const reach::SurfaceReach& surface, int index, int arm_index) {
  const bool top = surface.Reachable(index, reach::Grasp::kTop, arm_index);
  const bool side = surface.Reachable(index, reach::Grasp::kSide, arm_index);
  return top && side ? "both" : top ? "top" : side ? "side" : "neither";
}

int RunReach(const ReachCommandOptions& options) {
  const std::optional<ComposedScenario> composed = LoadAndCompose(options.scenario, options.seed);
  if (!composed) return core::kExitBadInput;
  const scenario::Scenario& scenario = composed->scenario;
  const world::ComposedWorld& world = composed->world;

  std::vector<control::Arm> arms;
  if (options.arm != "left") arms.push_back(control::Arm::kRight);
  if (options.arm != "right") arms.push_back(control::Arm::kLeft);
  reach::ReachOptions reach_options;
  reach_options.height = options.height;
  reach_options.grid = options.grid;
  // The same generator seed a job of this scenario and seed gives the robot.
  reach_options.seed = scenario.seed + options.seed;
  reach_options.check_collisions = !options.no_collisions;
  const reach::ReachMap map = reach::ComputeReachMap(world, arms, reach_options);

  const auto& robot = *world.robot;
  ordered_json out;
  out["scenario"] = scenario.name;
  out["file"] = scenario.file.string();
  out["seed"] = options.seed;
  out["robot"] = {{"base", {Round(robot.base[0]), Round(robot.base[1]), Round(robot.base[2])}},
                  {"torso", Round(robot.torso)}};
  out["height"] = options.height;
  out["grid"] = options.grid;
  out["collisions_checked"] = reach_options.check_collisions;
  out["side_grasp"] = "tool x horizontal, from the base origin towards the point";
  ordered_json surfaces = ordered_json::array();
  for (const reach::SurfaceReach& surface : map.surfaces) {
    const reach::SurfaceGrid& grid = surface.grid;
    ordered_json item = {{"name", grid.name},
                         {"top", Round(grid.top_z)},
                         {"size", {Round(2 * grid.half[0]), Round(2 * grid.half[1])}},
                         {"cells", {grid.nx, grid.ny}},
                         {"cell", {Round(grid.cell_x()), Round(grid.cell_y())}}};
    ordered_json per_arm = ordered_json::array();
    for (int a = -1; a < static_cast<int>(surface.arms.size()); ++a) {
      // "either" (a = -1) only when there is more than one arm.
      if (a == -1 && surface.arms.size() < 2) continue;
      ordered_json entry = {
          {"arm", a < 0 ? std::string("either") : std::string(control::ArmName(surface.arms[a].arm))}};
      for (reach::Grasp grasp : reach::kGrasps)
        entry[std::string(reach::GraspName(grasp))] = SummaryJson(surface.Summarize(grasp, map.X_WBase, a));
      if (a >= 0) {
        const Misses misses = CountMisses(surface, a);
        entry["out_of_reach"] = misses.out_of_reach;
        entry["collides"] = misses.collides;
        if (!misses.first_collision.empty()) entry["first_collision"] = misses.first_collision;
      }
      ordered_json cells = ordered_json::array();
      for (int j = 0; j < grid.ny; ++j) {
        for (int i = 0; i < grid.nx; ++i) {
          const Eigen::Vector3d p = grid.CellCenter(i, j, 0.0);
          cells.push_back({Round(p.x()), Round(p.y()), CellWord(surface, j * grid.nx + i, a)});
        }
      }
      entry["cells"] = cells;
      per_arm.push_back(entry);
    }
    item["arms"] = per_arm;
    surfaces.push_back(item);
  }
  out["surfaces"] = surfaces;

  if (options.json) {
    std::cout << out.dump(2, ' ', false, ordered_json::error_handler_t::replace) << '\n';
  } else {
    std::cout << fmt::format(
        "reach {} ({}, seed {}): base ({}, {}, {}), torso {} m; tool {} m above each surface, grid {} m, "
        "collisions {}\n",
        scenario.name, scenario.file.string(), options.seed, Round(robot.base[0]), Round(robot.base[1]),
        Round(robot.base[2]), Round(robot.torso), options.height, options.grid,
        reach_options.check_collisions ? "checked" : "not checked");
    for (const auto& item : out["surfaces"]) {
      std::cout << fmt::format("{} (top at z {} m, {} x {} m, {} x {} cells)\n",
                               item["name"].get<std::string>(), item["top"].get<double>(),
                               item["size"][0].get<double>(), item["size"][1].get<double>(),
                               item["cells"][0].get<int>(), item["cells"][1].get<int>());
      for (const auto& entry : item["arms"]) {
        const std::string arm = entry["arm"].get<std::string>();
        for (const char* grasp : {"top", "side"}) {
          const auto& s = entry[grasp];
          std::string text;
          if (s["cells"].get<int>() == 0) {
            text = "0.000 m^2 (  0.0 %)";
          } else {
            text = fmt::format(
                "{:.3f} m^2 ({:5.1f} %)  x [{:.2f}, {:.2f}]  y [{:.2f}, {:.2f}]  {:.2f}-{:.2f} m from the "
                "base",
                s["area"].get<double>(), 100.0 * s["fraction"].get<double>(), s["x"][0].get<double>(),
                s["x"][1].get<double>(), s["y"][0].get<double>(), s["y"][1].get<double>(),
                s["distance"][0].get<double>(), s["distance"][1].get<double>());
          }
          std::cout << fmt::format("  {:<6} {:<4} {}\n", arm, grasp, text);
        }
        if (entry.contains("out_of_reach")) {
          std::cout << fmt::format(
              "  {:<6} missed grasps: {} out of reach, {} in collision{}\n", arm,
              entry["out_of_reach"].get<int>(), entry["collides"].get<int>(),
              entry.contains("first_collision")
                  ? fmt::format(" (e.g. {})", entry["first_collision"].get<std::string>())
                  : "");
        }
      }
    }
  }
  if (!options.out.empty()) {
    const reach::ReachPicture picture = reach::DrawReachMap(world, map, {options.width, options.height_px});
    render::WritePng(picture.image, options.out);
    std::cerr << fmt::format("wrote {} ({}x{})\n", options.out, picture.image.width, picture.image.height);
  }
  return core::kExitOk;
}

// A check for a length option: in [low, high] metres, said so with the unit.
CLI::Validator MetresIn(double low, double high, const std::string& what) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !(value >= low && value <= high)) {
          return fmt::format("{} must be in [{}, {}] m, got {}", what, low, high, text);
        }
        return "";
      },
      fmt::format("in [{}, {}] m", low, high));
}

}  // namespace

void AddReachCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<ReachCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "reach", "Map where the robot's arms reach each surface of a scenario with a top and a side grasp");
  command->add_option("SCENARIO", options->scenario, "the *.scenario.yaml file")->required();
  command->add_option("--arm", options->arm, "right, left or both (default right)")
      ->check(CLI::IsMember({"right", "left", "both"}));
  command
      ->add_option("--height", options->height,
                   "tool frame height above each surface, m (default 0.03: a 5 cm block's grasp height)")
      ->check(MetresIn(0.0, 1.0, "the tool height above the surface"));
  command->add_option("--grid", options->grid, "side of the map's cells, m (default 0.02)")
      ->check(MetresIn(0.005, 0.5, "the cell side"));
  command->add_option("--seed", options->seed,
                      "job seed added to the scenario's seed (its randomization and IK's restarts)");
  command->add_flag("--no-collisions", options->no_collisions,
                    "count an IK solution as reachable even when an arm link is in the furniture");
  command->add_option("-o,--out", options->out,
                      "draw the map over a plan view of the world into this PNG file");
  AddImageSizeOption(command, &options->width, &options->height_px, 320, 240,
                     "image size for -o as WIDTHxHEIGHT, at least 320x240 (default 960x720)");
  command->add_flag("--json", options->json, "machine-readable output on stdout (with every cell)");
  command->callback([options, &context] { context.exit_code = RunReach(*options); });
}

}  // namespace roboflow::cli
