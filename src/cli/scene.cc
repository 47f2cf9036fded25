// `roboflow scene SCENARIO [--seed N] [--render OUT.png] [--camera NAME]
// [--size WxH] [--mjcf OUT.xml] [--json]`: composes the scenario's world and reports what
// it contains; optionally renders a picture or writes the composed MJCF (with
// the files it needs beside it). A bad scenario prints its diagnostics and
// exits 3.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command.h"
#include "roboflow/core/exit_codes.h"
#include "roboflow/render/offscreen_renderer.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/world/changes.h"
#include "roboflow/world/compose.h"
#include "roboflow/world/marker.h"

namespace roboflow::cli {
namespace {

using nlohmann::ordered_json;

struct SceneOptions {
  std::string scenario;
  std::uint64_t seed = 0;
  std::string render;
  std::string camera;
  std::string mjcf;
  int width = 960;
  int height = 720;
  bool json = false;
};

ordered_json Vector(std::initializer_list<double> values) {
  ordered_json array = ordered_json::array();
  // Millimetre / milliradian precision is what a person reads; JSON keeps it
  // stable across runs too.
  for (double value : values) array.push_back(std::round(value * 1e4) / 1e4);
  return array;
}

double YawOf(const mjtNum* quat) {
  return std::atan2(2 * (quat[0] * quat[3] + quat[1] * quat[2]),
                    1 - 2 * (quat[2] * quat[2] + quat[3] * quat[3]));
}

ordered_json Describe(const scenario::Scenario& scenario, const world::ComposedWorld& world,
                      std::uint64_t seed) {
  const mjModel* m = world.model.get();
  core::DataPtr data = core::MakeData(m);
  world::ResetToInitialState(world, data.get());
  ordered_json out;
  out["scenario"] = scenario.name;
  out["file"] = scenario.file.string();
  out["seed"] = seed;
  out["model"] = {{"nbody", m->nbody},
                  {"ngeom", m->ngeom},
                  {"nq", m->nq},
                  {"nv", m->nv},
                  {"nu", m->nu},
                  {"nmocap", m->nmocap},
                  {"timestep", m->opt.timestep},
                  {"nconmax", m->nconmax},
                  {"njmax", m->njmax}};
  if (world.robot) {
    const auto& robot = *world.robot;
    out["robot"] = {{"base", Vector({robot.base[0], robot.base[1], robot.base[2]})},
                    {"torso", robot.torso},
                    {"head", Vector({robot.head_pan, robot.head_tilt})},
                    {"left_arm", Vector({robot.left[0], robot.left[1], robot.left[2], robot.left[3],
                                         robot.left[4], robot.left[5], robot.left[6]})},
                    {"right_arm", Vector({robot.right[0], robot.right[1], robot.right[2], robot.right[3],
                                          robot.right[4], robot.right[5], robot.right[6]})},
                    {"gripper_gap", robot.gripper_gap}};
  }
  ordered_json furniture = ordered_json::array();
  for (const world::FurnitureEntry& entry : world.index.furniture) {
    ordered_json item = {{"name", entry.name},
                         {"type", std::string(scenario::FurnitureTypeName(entry.type))},
                         {"pose", Vector({entry.pose.x, entry.pose.y, entry.pose.yaw})},
                         {"size", Vector({entry.size[0], entry.size[1], entry.size[2]})},
                         {"reserved", entry.reserved}};
    ordered_json surfaces = ordered_json::array();
    for (const world::SurfaceEntry& surface : world.index.surfaces) {
      if (surface.furniture != entry.name) continue;
      surfaces.push_back(
          {{"name", surface.geometry.name}, {"top", std::round(surface.geometry.top_z * 1e4) / 1e4}});
    }
    item["surfaces"] = surfaces;
    ordered_json drawers = ordered_json::array();
    for (const world::DrawerEntry& drawer : world.index.drawers) {
      if (drawer.furniture != entry.name) continue;
      drawers.push_back({{"name", drawer.name}, {"travel", drawer.travel}, {"marker", drawer.marker_id}});
    }
    if (!drawers.empty()) item["drawers"] = drawers;
    furniture.push_back(item);
  }
  out["furniture"] = furniture;
  ordered_json objects = ordered_json::array();
  ordered_json reserved = ordered_json::array();
  for (const world::ObjectEntry& entry : world.index.objects) {
    const world::ObjectPose pose = world::CurrentPose(data.get(), entry);
    ordered_json item = {
        {"name", entry.name},
        {"type", std::string(scenario::ObjectTypeName(entry.type))},
        {"position", Vector({pose.p_W[0], pose.p_W[1], pose.p_W[2]})},
        {"yaw", std::round(YawOf(pose.q_W.data()) * 1e4) / 1e4},
        {"size", Vector({entry.geometry.size[0], entry.geometry.size[1], entry.geometry.size[2]})},
        {"mass", std::round(m->body_mass[entry.body_id] * 1e4) / 1e4}};
    if (entry.fixed) item["fixed"] = true;
    if (entry.reserved) {
      reserved.push_back(item);
    } else {
      item["on"] = entry.support;
      objects.push_back(item);
    }
  }
  out["objects"] = objects;
  out["reserved"] = reserved;
  ordered_json markers = ordered_json::array();
  for (const world::MarkerEntry& marker : world.index.markers) {
    markers.push_back({{"name", marker.name},
                       {"id", marker.id},
                       {"dictionary", world::kMarkerDictionaryName},
                       {"size", marker.size},
                       {"on", marker.attached_to}});
  }
  out["markers"] = markers;
  ordered_json locations = ordered_json::array();
  for (const world::LocationEntry& location : world.index.locations) {
    locations.push_back(
        {{"name", location.name}, {"pose", Vector({location.pose.x, location.pose.y, location.pose.yaw})}});
  }
  out["locations"] = locations;
  ordered_json cameras = ordered_json::array();
  for (const world::CameraEntry& camera : world.index.cameras) {
    cameras.push_back({{"name", camera.name},
                       {"pos", Vector({camera.pos[0], camera.pos[1], camera.pos[2]})},
                       {"lookat", Vector({camera.lookat[0], camera.lookat[1], camera.lookat[2]})}});
  }
  if (mj_name2id(m, mjOBJ_CAMERA, "head_camera") >= 0) {
    cameras.push_back({{"name", "head_camera"}, {"robot", true}});
  }
  out["cameras"] = cameras;
  return out;
}

std::string Numbers(const ordered_json& array) {
  std::string text = "(";
  for (size_t i = 0; i < array.size(); ++i)
    text += fmt::format("{}{}", i == 0 ? "" : ", ", array[i].get<double>());
  return text + ")";
}

void PrintText(const ordered_json& scene) {
  std::cout << fmt::format("scene {} ({}, seed {})\n", scene["scenario"].get<std::string>(),
                           scene["file"].get<std::string>(), scene["seed"].get<std::uint64_t>());
  const auto& model = scene["model"];
  std::cout << fmt::format(
      "model: nbody {}, ngeom {}, nq {}, nv {}, nu {}, nmocap {}; timestep {} s; nconmax {}, njmax {}\n",
      model["nbody"].get<int>(), model["ngeom"].get<int>(), model["nq"].get<int>(), model["nv"].get<int>(),
      model["nu"].get<int>(), model["nmocap"].get<int>(), model["timestep"].get<double>(),
      model["nconmax"].get<int>(), model["njmax"].get<int>());
  if (scene.contains("robot")) {
    const auto& robot = scene["robot"];
    std::cout << fmt::format(
        "robot: base {} torso {} m, head {}, gripper gap {} m\n  left arm {}\n  right arm {}\n",
        Numbers(robot["base"]), robot["torso"].get<double>(), Numbers(robot["head"]),
        robot["gripper_gap"].get<double>(), Numbers(robot["left_arm"]), Numbers(robot["right_arm"]));
  }
  std::cout << "furniture:\n";
  for (const auto& item : scene["furniture"]) {
    std::string surfaces;
    for (const auto& surface : item["surfaces"]) {
      surfaces += fmt::format("{}{} at z {}", surfaces.empty() ? "" : ", ",
                              surface["name"].get<std::string>(), surface["top"].get<double>());
    }
    std::cout << fmt::format("  {:<16} {:<9} pose {} size {}{}{}\n", item["name"].get<std::string>(),
                             item["type"].get<std::string>(), Numbers(item["pose"]), Numbers(item["size"]),
                             surfaces.empty() ? "" : "  surfaces: " + surfaces,
                             item["reserved"].get<bool>() ? "  [reserved: arrives with a place event]" : "");
    if (item.contains("drawers")) {
      for (const auto& drawer : item["drawers"]) {
        std::cout << fmt::format("    drawer {} travel {} m, marker id {}\n",
                                 drawer["name"].get<std::string>(), drawer["travel"].get<double>(),
                                 drawer["marker"].get<int>());
      }
    }
  }
  auto print_objects = [](const ordered_json& objects, bool reserved) {
    for (const auto& item : objects) {
      // A fixed object's mass moves nothing: say that it is fixed instead.
      const std::string weight =
          item.contains("fixed") ? "fixed" : fmt::format("mass {} kg", item["mass"].get<double>());
      std::cout << fmt::format("  {:<16} {:<7} at {} yaw {} size {} {}{}\n", item["name"].get<std::string>(),
                               item["type"].get<std::string>(), Numbers(item["position"]),
                               item["yaw"].get<double>(), Numbers(item["size"]), weight,
                               reserved ? "" : fmt::format(" on {}", item["on"].get<std::string>()));
    }
  };
  std::cout << "objects:\n";
  print_objects(scene["objects"], false);
  if (!scene["reserved"].empty()) {
    std::cout << "reserved (parked off-stage until their place event):\n";
    print_objects(scene["reserved"], true);
  }
  if (!scene["markers"].empty()) {
    std::cout << "markers:\n";
    for (const auto& marker : scene["markers"]) {
      std::cout << fmt::format(
          "  {:<24} id {:<2} ({}) {} m on {}\n", marker["name"].get<std::string>(), marker["id"].get<int>(),
          marker["dictionary"].get<std::string>(), marker["size"].get<double>(),
          marker["on"].get<std::string>().empty() ? "a free card" : marker["on"].get<std::string>());
    }
  }
  if (!scene["locations"].empty()) {
    std::cout << "locations:\n";
    for (const auto& location : scene["locations"]) {
      std::cout << fmt::format("  {:<16} {}\n", location["name"].get<std::string>(),
                               Numbers(location["pose"]));
    }
  }
  std::cout << "cameras:\n";
  for (const auto& camera : scene["cameras"]) {
    if (camera.contains("robot")) {
      std::cout << fmt::format("  {:<16} (the robot's)\n", camera["name"].get<std::string>());
    } else {
      std::cout << fmt::format("  {:<16} pos {} lookat {}\n", camera["name"].get<std::string>(),
                               Numbers(camera["pos"]), Numbers(camera["lookat"]));
    }
  }
}

// The camera to render: the one asked for, else the scenario's first
// observer camera, else a view from the front-left above the stage.
render::CameraSpec ChooseCamera(const world::ComposedWorld& world, const std::string& name) {
  const mjModel* m = world.model.get();
  if (!name.empty()) return render::NamedCamera{name};
  if (!world.index.cameras.empty()) return render::NamedCamera{world.index.cameras.front().name};
  render::LookAtCamera camera;
  const Eigen::Vector3d center(m->stat.center[0], m->stat.center[1], 0.5);
  const double distance = 0.9 * m->stat.extent;
  camera.p_WTarget = center;
  camera.p_WEye = center + distance * Eigen::Vector3d(0.55, -0.6, 0.58).normalized();
  camera.fovy_deg = 45.0;
  return camera;
}

}  // namespace

std::optional<ComposedScenario> LoadAndCompose(const std::string& file, std::uint64_t seed) {
  scenario::ScenarioLoadResult loaded = scenario::LoadScenario(file);
  if (!loaded.scenario) {
    std::cerr << loaded.diagnostics.FormatAll();
    return std::nullopt;
  }
  if (loaded.diagnostics.warning_count() > 0) std::cerr << loaded.diagnostics.FormatAll();
  scenario::Scenario scenario = scenario::ApplyRandomization(*loaded.scenario, seed);
  world::ComposeResult composed = world::ComposeWorld(scenario);
  if (!composed.world) {
    std::cerr << composed.diagnostics.FormatAll();
    return std::nullopt;
  }
  return ComposedScenario{std::move(scenario), std::move(*composed.world)};
}

CLI::Option* AddImageSizeOption(CLI::App* command, int* width, int* height, int min_width, int min_height,
                                const std::string& help) {
  return command
      ->add_option(
          "--size",
          [=](const CLI::results_t& values) {
            int w = 0, h = 0;
            if (values.size() != 1 || std::sscanf(values[0].c_str(), "%dx%d", &w, &h) != 2 || w < min_width ||
                h < min_height) {
              return false;
            }
            *width = w;
            *height = h;
            return true;
          },
          help)
      ->type_name("WxH");
}

namespace {

int RunScene(const SceneOptions& options) {
  const std::optional<ComposedScenario> composed = LoadAndCompose(options.scenario, options.seed);
  if (!composed) return core::kExitBadInput;
  const scenario::Scenario& scenario = composed->scenario;
  const world::ComposedWorld& world = composed->world;
  const mjModel* m = world.model.get();

  if (!options.camera.empty() && mj_name2id(m, mjOBJ_CAMERA, options.camera.c_str()) < 0) {
    std::string known;
    for (int i = 0; i < m->ncam; ++i)
      known += fmt::format("{}{}", i == 0 ? "" : ", ", mj_id2name(m, mjOBJ_CAMERA, i));
    std::cerr << fmt::format("roboflow scene: no camera '{}' in the world (cameras: {})\n", options.camera,
                             known);
    return core::kExitBadCommandLine;
  }

  const ordered_json scene = Describe(scenario, world, options.seed);
  if (options.json) {
    // The file's name is bytes: in another encoding it shows as U+FFFD.
    std::cout << scene.dump(2, ' ', false, ordered_json::error_handler_t::replace) << '\n';
  } else {
    PrintText(scene);
  }

  if (!options.mjcf.empty()) {
    world::WriteStandalone(world, options.mjcf);
    std::cerr << fmt::format("wrote {} and {} files beside it\n", options.mjcf, world.files.size());
  }
  if (!options.render.empty()) {
    core::DataPtr data = core::MakeData(m);
    world::ResetToInitialState(world, data.get());
    render::OffscreenRenderer renderer(*m, render::RenderPreset::kReport);
    const render::RgbImage image =
        renderer.RenderRgb(*data, ChooseCamera(world, options.camera), {options.width, options.height});
    render::WritePng(image, options.render);
    std::cerr << fmt::format("wrote {} ({}x{})\n", options.render, image.width, image.height);
  }
  return core::kExitOk;
}

}  // namespace

void AddSceneCommand(CLI::App& app, CommandContext& context) {
  auto options = std::make_shared<SceneOptions>();
  CLI::App* command = app.add_subcommand(
      "scene", "Compose a scenario's world, report what it contains, render it or write its MJCF");
  command->add_option("SCENARIO", options->scenario, "the *.scenario.yaml file")->required();
  command->add_option("--seed", options->seed, "job seed added to the scenario's seed for its randomization");
  command->add_option("--render", options->render,
                      "render a picture of the initial state into this PNG file");
  command->add_option("--camera", options->camera,
                      "camera for --render: an observer camera of the scenario or head_camera (default: the "
                      "scenario's first camera, else an overview)");
  AddImageSizeOption(command, &options->width, &options->height, 1, 1,
                     "image size for --render as WIDTHxHEIGHT (default 960x720)");
  command->add_option("--mjcf", options->mjcf, "write the composed model here, with its files beside it");
  command->add_flag("--json", options->json, "machine-readable output on stdout");
  command->callback([options, &context] { context.exit_code = RunScene(*options); });
}

}  // namespace roboflow::cli
