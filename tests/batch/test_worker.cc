// A test double of `roboflow run` for the batch tests: takes the same
// arguments (run PROGRAM SCENARIO [--seed N] [--out DIR] [--images]
// [--video] [--similarity M] [--friction-scale X] [--mass-scale X]
// [--sensor-noise X]) and writes a result.json shaped like
// scenarios.md §4, a trace.jsonl, (with --images) PNG images and (with
// --video) a stand-in video.mp4, from a
// deterministic walk of the real program: every node takes its first output
// (its last one when the goal is to fail) until a terminal, at most
// kMaxSteps transitions. Faults and timing come from the environment:
//
//   ROBOFLOW_TEST_FAULT=KIND[@PATTERN][,...]   the contract shared with the
//       real `roboflow run` (docs/batch.md): KIND crash (abort), hang (sleep
//       until killed, with a child process in the same group), exit (exit 4
//       without a result), oom (allocate until refused: exit 5, as the real
//       one under a memory limit); PATTERN, when given, must occur in
//       "SCENARIO#SEED" for the fault to apply.
//   ROBOFLOW_TEST_WORKER_GOAL_FAIL=PATTERN     result failure, goal fail; PATTERN
//       is looked for in "SCENARIO#SEED key=value..." (the sweep values).
//   ROBOFLOW_TEST_WORKER_SLEEP_MS=N            sleep before writing.
//   ROBOFLOW_TEST_WORKER_SPIN_MS=N             burn CPU before writing.
//   ROBOFLOW_TEST_WORKER_PID_DIR=DIR           write DIR/<pid> for each process.
//   ROBOFLOW_TEST_WORKER_ERROR_TEXT=TEXT       an `error` text to report.

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "roboflow/core/exit_codes.h"
#include "roboflow/interpreter/trace.h"
#include "roboflow/lang/parser.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr int kMaxSteps = 20;

std::string Env(const char* name) {
  const char* value = std::getenv(name);
  return value == nullptr ? "" : value;
}

bool Matches(const std::string& pattern, const std::string& subject) {
  return pattern.empty() || subject.find(pattern) != std::string::npos;
}

// The faults of ROBOFLOW_TEST_FAULT that apply to this job.
std::vector<std::string> Faults(const std::string& subject) {
  std::vector<std::string> faults;
  std::stringstream list(Env("ROBOFLOW_TEST_FAULT"));
  std::string item;
  while (std::getline(list, item, ',')) {
    if (item.empty()) continue;
    const size_t at = item.find('@');
    const std::string kind = item.substr(0, at);
    const std::string pattern = at == std::string::npos ? "" : item.substr(at + 1);
    if (Matches(pattern, subject)) faults.push_back(kind);
  }
  return faults;
}

void WritePid(const std::string& dir) {
  if (dir.empty()) return;
  std::ofstream(fs::path(dir) / std::to_string(::getpid())) << ::getpid() << '\n';
}

std::uint32_t Crc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::string BigEndian(std::uint32_t value) {
  return {static_cast<char>(value >> 24), static_cast<char>(value >> 16), static_cast<char>(value >> 8),
          static_cast<char>(value)};
}

// A valid RGB PNG of one colour: zlib "stored" blocks need no compressor,
// which keeps this worker's start-up (and so the tests) fast.
std::string SolidPng(int width, int height, unsigned char r, unsigned char g, unsigned char b) {
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter: none
    for (int x = 0; x < width; ++x) raw += {static_cast<char>(r), static_cast<char>(g), static_cast<char>(b)};
  }
  std::string zlib = "\x78\x01";
  std::uint32_t a = 1, c = 0;
  for (unsigned char byte : raw) {
    a = (a + byte) % 65521;
    c = (c + a) % 65521;
  }
  for (size_t at = 0; at < raw.size() || at == 0; at += 65535) {
    const size_t length = std::min<size_t>(65535, raw.size() - at);
    const bool last = at + length >= raw.size();
    zlib += static_cast<char>(last ? 1 : 0);
    zlib += {static_cast<char>(length & 0xff), static_cast<char>(length >> 8)};
    zlib += {static_cast<char>(~length & 0xff), static_cast<char>((~length >> 8) & 0xff)};
    zlib += raw.substr(at, length);
    if (last) break;
  }
  zlib += BigEndian((c << 16) | a);
  auto chunk = [](const std::string& type, const std::string& data) {
    return BigEndian(static_cast<std::uint32_t>(data.size())) + type + data + BigEndian(Crc32(type + data));
  };
  const std::string header = BigEndian(static_cast<std::uint32_t>(width)) +
                             BigEndian(static_cast<std::uint32_t>(height)) + std::string("\x08\x02\0\0\0", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", header) + chunk("IDAT", zlib) +
         chunk("IEND", "");
}

int Fail(const std::string& message) {
  std::cerr << "test_worker: " << message << '\n';
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] != "run") return Fail("usage: test_worker run PROGRAM SCENARIO [options]");
  std::vector<std::string> positional;
  std::uint64_t seed = 0;
  fs::path out = ".";
  bool images = false;
  bool video = false;
  // The sweep values in the record's order (record::SweepJson).
  ordered_json sweep = ordered_json::object();
  const std::vector<std::pair<std::string, std::string>> sweep_options = {{"--similarity", "similarity"},
                                                                          {"--friction-scale", "friction"},
                                                                          {"--mass-scale", "mass"},
                                                                          {"--sensor-noise", "sensor_noise"}};
  std::map<std::string, double> sweep_values;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw std::runtime_error(arg + " needs a value");
      return args[++i];
    };
    if (arg == "--seed") {
      seed = std::stoull(value());
    } else if (arg == "--out") {
      out = value();
    } else if (std::any_of(sweep_options.begin(), sweep_options.end(),
                           [&](const auto& option) { return option.first == arg; })) {
      for (const auto& [option, key] : sweep_options) {
        if (option == arg) sweep_values[key] = std::stod(value());
      }
    } else if (arg == "--images") {
      images = true;
    } else if (arg == "--video") {
      video = true;
    } else if (arg.starts_with("-")) {
      return Fail("unknown option " + arg);
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 2) return Fail("need PROGRAM and SCENARIO");
  for (const auto& [option, key] : sweep_options) {
    if (auto found = sweep_values.find(key); found != sweep_values.end()) sweep[key] = found->second;
  }
  const std::string subject = positional[1] + "#" + std::to_string(seed);
  const std::string pid_dir = Env("ROBOFLOW_TEST_WORKER_PID_DIR");
  WritePid(pid_dir);
  std::cout << "test_worker:";
  for (const std::string& arg : args) std::cout << " " << arg;
  std::cout << std::endl;

  for (const std::string& fault : Faults(subject)) {
    if (fault == "crash") {
      std::cerr << "test_worker: injected crash, aborting" << std::endl;
      std::abort();
    }
    if (fault == "exit") {
      std::cerr << "test_worker: injected exit without a result" << std::endl;
      return 4;
    }
    if (fault == "oom") {
      std::cerr << "test_worker: injected allocation until refused" << std::endl;
      roboflow::core::ExitOnOutOfMemory();
      std::vector<std::unique_ptr<char[]>> blocks;
      for (;;) blocks.emplace_back(new char[std::size_t{64} << 20]);
    }
    if (fault == "hang") {
      std::cerr << "test_worker: injected hang" << std::endl;
      if (::fork() == 0) WritePid(pid_dir);  // the child hangs as well, in the same process group
      for (;;) ::pause();
    }
  }
  const auto start = std::chrono::steady_clock::now();
  if (const std::string sleep = Env("ROBOFLOW_TEST_WORKER_SLEEP_MS"); !sleep.empty())
    std::this_thread::sleep_for(std::chrono::milliseconds(std::stoi(sleep)));
  if (const std::string spin = Env("ROBOFLOW_TEST_WORKER_SPIN_MS"); !spin.empty()) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::stoi(spin));
    volatile unsigned long long sink = 0;
    while (std::chrono::steady_clock::now() < until) {
      for (int i = 0; i < 10000; ++i) sink = sink + static_cast<unsigned long long>(i) * 2654435761u;
    }
  }

  roboflow::lang::LoadResult program = roboflow::lang::LoadProgram(positional[0]);
  if (!program.program) return Fail("bad program:\n" + program.diagnostics.FormatAll());
  // The batch has validated the scenario; only its goal and expectation matter here.
  YAML::Node scenario;
  try {
    scenario = YAML::LoadFile(positional[1]);
  } catch (const std::exception& error) {
    return Fail(std::string("bad scenario: ") + error.what());
  }
  // The sweep values count too ("SCENARIO#SEED friction=0.3 mass=2"), so
  // that a test can make a rate depend on a swept value.
  std::string swept_subject = subject;
  for (auto it = sweep.begin(); it != sweep.end(); ++it)
    swept_subject += " " + it.key() + "=" + it.value().dump();
  const bool fail_goal = !Env("ROBOFLOW_TEST_WORKER_GOAL_FAIL").empty() &&
                         Matches(Env("ROBOFLOW_TEST_WORKER_GOAL_FAIL"), swept_subject);

  fs::create_directories(out);
  std::ofstream trace(out / "trace.jsonl");
  ordered_json edges = ordered_json::object();
  ordered_json outcomes = ordered_json::object();
  const roboflow::lang::Graph& graph = program.program->main();
  std::string current = graph.start;
  std::string result = "null";
  int steps = 0;
  for (; steps < kMaxSteps; ++steps) {
    const roboflow::lang::Node* node = graph.FindNode(current);
    if (node == nullptr) break;
    if (roboflow::lang::IsTerminal(node->kind)) {
      result = node->kind == roboflow::lang::NodeKind::kSuccess ? "success" : "failure";
      break;
    }
    const roboflow::lang::Edge& edge = fail_goal ? node->edges.back() : node->edges.front();
    const std::string key = roboflow::interpreter::EdgeKey(graph.name, node->name, edge.output);
    edges[key] = edges.value(key, 0) + 1;
    const std::string outcome = std::string(roboflow::lang::NodeKindName(node->kind)) + "." + edge.output;
    outcomes[outcome] = outcomes.value(outcome, 0) + 1;
    ordered_json line = {{"step", steps + 1},
                         {"graph", graph.name},
                         {"node", node->name},
                         {"output", edge.output},
                         {"next", edge.target}};
    if (images) {
      fs::create_directories(out / "images");
      char name[32];
      std::snprintf(name, sizeof(name), "step_%03d.png", steps + 1);
      std::ofstream(out / "images" / name, std::ios::binary)
          << SolidPng(32, 24, static_cast<unsigned char>(40 * steps), fail_goal ? 40 : 200, 90);
      // Listed in the step's trace line, as `roboflow run --images` does.
      line["images"] = ordered_json::array({std::string("images/") + name});
    }
    trace << line.dump() << '\n';
    current = edge.target;
  }
  const bool has_goal = scenario["goal"] && scenario["goal"].size() > 0;
  const std::string goal = !has_goal ? "null" : (fail_goal ? "fail" : "pass");
  ordered_json record;
  record["job"] = nullptr;
  record["suite"] = nullptr;
  record["program"] = positional[0];
  record["scenario"] = positional[1];
  record["seed"] = seed;
  record["sweep"] = sweep;
  record["status"] = result == "null" ? "timeout" : "ok";
  record["result"] = result == "null" ? ordered_json(nullptr) : ordered_json(result);
  record["goal"] = goal == "null" ? ordered_json(nullptr) : ordered_json(goal);
  if (const YAML::Node expect = scenario["expect"]) {
    bool met = true;
    if (expect["program"]) met = met && result == expect["program"].as<std::string>();
    if (expect["goal"]) met = met && goal == expect["goal"].as<std::string>();
    record["expected"] = met;
  } else {
    record["expected"] = nullptr;
  }
  record["transitions"] = steps;
  record["sim_time"] = 1.5 * steps;
  record["wall_time"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  record["steps"] = 750 * steps;
  record["edges"] = edges;
  record["outcomes"] = outcomes;
  const std::string error_text = Env("ROBOFLOW_TEST_WORKER_ERROR_TEXT");
  record["error"] = error_text.empty() ? ordered_json(nullptr) : ordered_json(error_text);
  record["versions"] = {{"roboflow", "test-worker"}, {"mujoco", "none"}};
  record["trace"] = "trace.jsonl";
  if (video) {
    std::ofstream(out / "video.mp4", std::ios::binary) << "not really a video";
    record["video"] = "video.mp4";
  }
  record["test_worker"] = true;
  std::ofstream(out / "result.json") << record.dump(2) << '\n';
  std::cout << "test_worker: " << record["status"].get<std::string>() << " " << result << std::endl;
  return record["status"] == "ok" ? 0 : 1;
}
