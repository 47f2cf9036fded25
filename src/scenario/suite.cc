// Reading and validating *.suite.yaml files (docs/scenarios.md §3).

#include "roboflow/scenario/suite.h"

#include <glob.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "parse_util.h"
#include "roboflow/core/files.h"
#include "roboflow/scenario/scenario.h"
#include "roboflow/yaml/reader.h"

namespace roboflow::scenario {
namespace {

namespace fs = std::filesystem;
using yaml::Context;
using yaml::MapReader;

constexpr long long kMaxSeeds = 100000;

// Files matching a glob(3) pattern (*, ?, [...]; no recursive **), sorted
// bytewise so the job order never depends on the locale.
std::vector<fs::path> Glob(const fs::path& pattern) {
  glob_t matches{};
  std::vector<fs::path> files;
  if (glob(pattern.c_str(), GLOB_NOSORT, nullptr, &matches) == 0) {
    for (size_t i = 0; i < matches.gl_pathc; ++i) {
      std::error_code error;
      fs::path path(matches.gl_pathv[i]);
      if (fs::is_regular_file(path, error)) files.push_back(path.lexically_normal());
    }
  }
  globfree(&matches);
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.native() < b.native(); });
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

class SuiteParser {
 public:
  SuiteParser(const fs::path& file, core::DiagnosticSink& sink)
      : file_(file),
        folder_(fs::absolute(file).lexically_normal().parent_path()),
        context_{file.string(), &sink, "suite"},
        sink_(sink) {}

  std::optional<Suite> Parse(const YAML::Node& root) {
    if (!detail::CheckKindAndVersion(root, context_, "roboflow_suite", "suite")) return std::nullopt;
    suite_.file = file_;
    MapReader top(root, context_, "the suite");
    top.Optional("roboflow_suite");
    if (auto node = top.Required("name")) {
      if (auto name = detail::ReadName(*node, context_, "suite name")) suite_.name = *name;
    }
    if (auto node = top.Required("entries")) {
      if (!node->IsSequence() || node->size() == 0) {
        // An empty value has no place of its own: point at its key.
        context_.Error(node->IsNull() ? *top.KeyNode("entries") : *node, "entries must be a non-empty list");
      } else {
        for (const YAML::Node& item : *node) {
          if (auto entry = ReadEntry(item)) suite_.entries.push_back(std::move(*entry));
        }
      }
    }
    top.Finish();
    if (sink_.has_errors()) return std::nullopt;
    return std::move(suite_);
  }

 private:
  SuitePath Relative(const fs::path& path) const { return {path.lexically_relative(folder_).string(), path}; }

  std::optional<SuiteEntry> ReadEntry(const YAML::Node& node) {
    MapReader reader(node, context_, "suite entry");
    if (!reader.ok()) return std::nullopt;
    SuiteEntry entry;
    entry.location = context_.Where(node);
    entry.seeds = {0};
    bool ok = true;
    if (auto value = reader.Required("program")) {
      if (auto written = yaml::ReadString(*value, context_, "program")) {
        const fs::path path = detail::ResolveBeside(file_, *written);
        std::error_code error;
        if (fs::is_regular_file(path, error)) {
          entry.program = Relative(path);
        } else {
          context_.Error(*value,
                         fmt::format("program file '{}' not found (looked for {})", *written, path.string()));
          ok = false;
        }
      } else {
        ok = false;
      }
    } else {
      ok = false;
    }
    if (auto value = reader.Required("scenarios")) {
      ok = ReadScenarios(*value, entry) && ok;
    } else {
      ok = false;
    }
    if (auto value = reader.Optional("seeds")) ok = ReadSeeds(*value, entry) && ok;
    if (auto value = reader.Optional("sweep")) ok = ReadSweep(*value, entry) && ok;
    reader.Finish();
    if (!ok) return std::nullopt;
    return entry;
  }

  bool ReadScenarios(const YAML::Node& node, SuiteEntry& entry) {
    if (!node.IsSequence() || node.size() == 0) {
      context_.Error(node, "scenarios must be a non-empty list of paths or glob patterns");
      return false;
    }
    bool ok = true;
    std::set<fs::path> seen;
    for (const YAML::Node& item : node) {
      std::optional<std::string> pattern = yaml::ReadString(item, context_, "scenario pattern");
      if (!pattern) {
        ok = false;
        continue;
      }
      const fs::path resolved = detail::ResolveBeside(file_, *pattern);
      std::vector<fs::path> files = Glob(resolved);
      if (files.empty()) {
        context_.Error(item, fmt::format("scenario pattern '{}' matches no file (looked for {})", *pattern,
                                         resolved.string()));
        ok = false;
        continue;
      }
      for (const fs::path& file : files) {
        if (!seen.insert(file).second) continue;
        ScenarioLoadResult loaded = LoadScenario(file);
        if (!loaded.scenario) {
          context_.Error(item, fmt::format("scenario '{}' (matched by '{}') is not valid:",
                                           Relative(file).relative, *pattern));
          ok = false;
        }
        sink_.Append(loaded.diagnostics);
        entry.scenarios.push_back(Relative(file));
      }
    }
    std::sort(entry.scenarios.begin(), entry.scenarios.end(),
              [](const SuitePath& a, const SuitePath& b) { return a.path.native() < b.path.native(); });
    return ok;
  }

  bool ReadSeeds(const YAML::Node& node, SuiteEntry& entry) {
    if (node.IsSequence()) {
      if (node.size() == 0) {
        context_.Error(node, "seeds must be a count or a non-empty list of seeds");
        return false;
      }
      entry.seeds.clear();
      std::set<long long> seen;
      for (const YAML::Node& item : node) {
        std::optional<long long> seed = yaml::ReadInt(item, context_, "seed");
        if (!seed) return false;
        if (*seed < 0) {
          context_.Error(item, fmt::format("seed must be a non-negative integer, not {}", *seed));
          return false;
        }
        if (!seen.insert(*seed).second) {
          context_.Error(item, fmt::format("seed {} is listed twice", *seed));
          return false;
        }
        entry.seeds.push_back(static_cast<std::uint64_t>(*seed));
      }
      return true;
    }
    std::optional<long long> count = yaml::ReadInt(node, context_, "seeds");
    if (!count) return false;
    if (*count < 1 || *count > kMaxSeeds) {
      context_.Error(node, fmt::format("seeds must be within 1..{}, not {}", kMaxSeeds, *count));
      return false;
    }
    entry.seeds.clear();
    for (long long seed = 0; seed < *count; ++seed) entry.seeds.push_back(static_cast<std::uint64_t>(seed));
    return true;
  }

  bool ReadSweep(const YAML::Node& node, SuiteEntry& entry) {
    MapReader reader(node, context_, "sweep");
    if (!reader.ok()) return false;
    Sweep sweep;
    bool ok = true;
    bool any = false;
    for (SweepQuantity quantity : kSweepQuantities) {
      const std::string key(SweepKey(quantity));
      std::optional<YAML::Node> list = reader.Optional(key);
      if (!list) continue;
      any = true;
      const std::string what = "sweep." + key;
      std::optional<std::vector<double>> values = yaml::ReadDoubles(*list, context_, what, -1);
      if (!values) {
        ok = false;
        continue;
      }
      std::set<double> seen;
      for (size_t i = 0; i < values->size(); ++i) {
        const double value = (*values)[i];
        if (const std::optional<std::string> bad = CheckSweepValue(quantity, value)) {
          context_.Error((*list)[i], fmt::format("{} values {}, not {}", what, *bad, value));
          ok = false;
        } else if (!seen.insert(value).second) {
          // Two equal values would be one job listed twice.
          context_.Error((*list)[i], fmt::format("{} value {} is listed twice", what, value));
          ok = false;
        }
      }
      sweep[quantity] = *values;
    }
    const int errors = sink_.error_count();
    reader.Finish();
    if (sink_.error_count() != errors) return false;
    if (!any) {
      context_.Error(node, "sweep needs at least one parameter: similarity, friction, mass or sensor_noise");
      return false;
    }
    if (ok) entry.sweep = sweep;
    return ok;
  }

  fs::path file_;
  fs::path folder_;
  Context context_;
  core::DiagnosticSink& sink_;
  Suite suite_;
};

}  // namespace

std::string_view SweepKey(SweepQuantity quantity) {
  switch (quantity) {
    case SweepQuantity::kSimilarity:
      return "similarity";
    case SweepQuantity::kFriction:
      return "friction";
    case SweepQuantity::kMass:
      return "mass";
    case SweepQuantity::kSensorNoise:
      return "sensor_noise";
  }
  return "unknown";
}

std::string_view SweepAxis(SweepQuantity quantity) {
  switch (quantity) {
    case SweepQuantity::kSimilarity:
      return "similarity threshold";
    case SweepQuantity::kFriction:
      return "object friction scale";
    case SweepQuantity::kMass:
      return "object mass scale";
    case SweepQuantity::kSensorNoise:
      return "sensor noise scale";
  }
  return "unknown";
}

std::optional<std::string> CheckSweepValue(SweepQuantity quantity, double value) {
  // Scales beyond kMaxSweepScale make no world a tabletop has (a 100 times
  // heavier block weighs 8 kg) and let MuJoCo's solver, not the program,
  // decide the outcome.
  constexpr double kMaxSweepScale = 100.0;
  switch (quantity) {
    case SweepQuantity::kSimilarity:
      if (!(value > 0.0)) return "must be positive";
      break;
    case SweepQuantity::kMass:
      if (!(value > 0.0 && value <= kMaxSweepScale)) return fmt::format("must be in (0, {}]", kMaxSweepScale);
      break;
    case SweepQuantity::kFriction:
    case SweepQuantity::kSensorNoise:
      if (!(value >= 0.0 && value <= kMaxSweepScale))
        return fmt::format("must be in [0, {}]", kMaxSweepScale);
      break;
  }
  if (!std::isfinite(value)) return "must be finite";
  return std::nullopt;
}

std::optional<double>& SweepPoint::operator[](SweepQuantity quantity) {
  return const_cast<std::optional<double>&>(std::as_const(*this)[quantity]);
}

const std::optional<double>& SweepPoint::operator[](SweepQuantity quantity) const {
  switch (quantity) {
    case SweepQuantity::kSimilarity:
      return similarity;
    case SweepQuantity::kFriction:
      return friction;
    case SweepQuantity::kMass:
      return mass;
    case SweepQuantity::kSensorNoise:
      return sensor_noise;
  }
  return similarity;
}

std::string SweepPointText(const SweepPoint& point) {
  std::string text;
  for (SweepQuantity quantity : kSweepQuantities) {
    if (const std::optional<double>& value = point[quantity]) {
      if (!text.empty()) text += ", ";
      // The shortest text that reads back to the same double (as in ids).
      char buffer[64];
      const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), *value);
      text += fmt::format("{} {}", SweepKey(quantity),
                          error == std::errc() ? std::string(buffer, end) : fmt::format("{}", *value));
    }
  }
  return text;
}

std::vector<double>& Sweep::operator[](SweepQuantity quantity) {
  return const_cast<std::vector<double>&>(std::as_const(*this)[quantity]);
}

const std::vector<double>& Sweep::operator[](SweepQuantity quantity) const {
  switch (quantity) {
    case SweepQuantity::kSimilarity:
      return similarity;
    case SweepQuantity::kFriction:
      return friction;
    case SweepQuantity::kMass:
      return mass;
    case SweepQuantity::kSensorNoise:
      return sensor_noise;
  }
  return similarity;
}

std::vector<SweepPoint> Sweep::Points() const {
  std::vector<SweepPoint> points{SweepPoint{}};
  for (SweepQuantity quantity : kSweepQuantities) {
    const std::vector<double>& values = (*this)[quantity];
    if (values.empty()) continue;
    std::vector<SweepPoint> product;
    for (const SweepPoint& point : points) {
      for (double value : values) {
        SweepPoint next = point;
        next[quantity] = value;
        product.push_back(next);
      }
    }
    points = std::move(product);
  }
  return points;
}

std::vector<SuiteJob> ExpandJobs(const Suite& suite) {
  std::vector<SuiteJob> jobs;
  for (const SuiteEntry& entry : suite.entries) {
    const std::vector<SweepPoint> points = entry.sweep ? entry.sweep->Points() : std::vector<SweepPoint>{{}};
    for (const SuitePath& scenario : entry.scenarios) {
      for (std::uint64_t seed : entry.seeds) {
        for (const SweepPoint& point : points) jobs.push_back({entry.program, scenario, seed, point});
      }
    }
  }
  return jobs;
}

SuiteLoadResult ParseSuite(std::string_view text, const std::filesystem::path& file) {
  SuiteLoadResult result;
  if (std::optional<YAML::Node> root = yaml::ParseText(text, file.string(), result.diagnostics, "suite")) {
    SuiteParser parser(file, result.diagnostics);
    result.suite = parser.Parse(*root);
  }
  if (result.diagnostics.has_errors()) result.suite.reset();
  return result;
}

SuiteLoadResult LoadSuite(const std::filesystem::path& file) {
  std::optional<std::string> text = core::ReadFile(file);
  if (!text) {
    SuiteLoadResult result;
    result.diagnostics.Error("suite", "cannot read file", {file.string(), 0, 0});
    return result;
  }
  return ParseSuite(*text, file);
}

}  // namespace roboflow::scenario
