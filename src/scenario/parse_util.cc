#include "parse_util.h"

#include <array>

#include <fmt/format.h>

namespace roboflow::scenario::detail {
namespace {

// The first key of every RoboFlow file names its kind.
constexpr std::array<std::pair<std::string_view, std::string_view>, 5> kKinds{{
    {"roboflow", "program"},
    {"roboflow_action", "action"},
    {"roboflow_scenario", "scenario"},
    {"roboflow_demo", "demonstration"},
    {"roboflow_suite", "suite"},
}};

}  // namespace

bool CheckKindAndVersion(const YAML::Node& root, const yaml::Context& context, std::string_view kind_key,
                         std::string_view noun) {
  if (!root.IsMap() || root.size() == 0) {
    context.Error(root, fmt::format("a {} file must be a mapping starting with '{}: 1'", noun, kind_key));
    return false;
  }
  const YAML::Node first_key = root.begin()->first;
  const std::string first = first_key.IsScalar() ? first_key.Scalar() : std::string();
  std::optional<YAML::Node> version;
  for (auto it = root.begin(); it != root.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == kind_key) version = it->second;
  }
  if (!version) {
    std::string hint;
    for (const auto& [key, kind] : kKinds) {
      if (key == first) hint = fmt::format(" (this file starts with '{}': it is a {} file)", key, kind);
    }
    context.Error(
        root, "version",
        fmt::format("missing key '{}': a {} file starts with '{}: 1'{}", kind_key, noun, kind_key, hint));
    return false;
  }
  if (first != kind_key) {
    context.Error(first_key, "version",
                  fmt::format("'{}' must be the first key of a {} file", kind_key, noun));
    return false;
  }
  yaml::Context version_context = context;
  version_context.rule = "version";
  std::optional<long long> number = yaml::ReadInt(*version, version_context, kind_key);
  if (!number) return false;
  if (*number != 1) {
    context.Error(*version, "version",
                  fmt::format("unsupported {} version {} (this build reads version 1)", noun, *number));
    return false;
  }
  return true;
}

std::string LineColumn(const core::SourceLocation& location) {
  return fmt::format("{}:{}", location.line, location.column);
}

std::optional<std::string> ReadName(const YAML::Node& node, const yaml::Context& context,
                                    std::string_view what) {
  std::optional<std::string> name = yaml::ReadString(node, context, what);
  if (!name) return std::nullopt;
  if (!yaml::IsIdentifier(*name)) {
    context.Error(node, fmt::format("{} '{}' must match [a-z][a-z0-9_]*", what, *name));
    return std::nullopt;
  }
  return name;
}

std::optional<std::string> ReadPlaceName(const YAML::Node& node, const yaml::Context& context,
                                         std::string_view what) {
  std::optional<std::string> name = yaml::ReadString(node, context, what);
  if (!name) return std::nullopt;
  const size_t dot = name->find('.');
  const bool ok = dot == std::string::npos
                      ? yaml::IsIdentifier(*name)
                      : yaml::IsIdentifier(name->substr(0, dot)) && yaml::IsIdentifier(name->substr(dot + 1));
  if (!ok) {
    context.Error(node, fmt::format("{} '{}' must match [a-z][a-z0-9_]* or <furniture>.<part> (e.g. "
                                    "cabinet.drawer_1)",
                                    what, *name));
    return std::nullopt;
  }
  return name;
}

std::optional<double> ReadPositive(const YAML::Node& node, const yaml::Context& context,
                                   std::string_view what) {
  std::optional<double> value = yaml::ReadDouble(node, context, what);
  if (!value) return std::nullopt;
  if (!(*value > 0.0)) {
    context.Error(node, fmt::format("{} must be positive, not {}", what, *value));
    return std::nullopt;
  }
  return value;
}

std::optional<double> ReadLength(const YAML::Node& node, const yaml::Context& context,
                                 std::string_view what) {
  std::optional<double> value = ReadPositive(node, context, what);
  if (value && *value > kMaxLength) {
    context.Error(node, fmt::format("{} must be at most {} m, not {}", what, kMaxLength, *value));
    return std::nullopt;
  }
  return value;
}

std::optional<double> ReadInRange(const YAML::Node& node, const yaml::Context& context, std::string_view what,
                                  double low, double high, std::string_view unit) {
  std::optional<double> value = yaml::ReadDouble(node, context, what);
  if (!value) return std::nullopt;
  if (*value < low || *value > high) {
    context.Error(node, fmt::format("{} must be within {}..{}{}, not {}", what, low, high, unit, *value));
    return std::nullopt;
  }
  return value;
}

std::optional<std::string> ReadChoice(const YAML::Node& node, const yaml::Context& context,
                                      std::string_view what,
                                      std::initializer_list<std::string_view> choices) {
  std::string list;
  for (std::string_view choice : choices) list += fmt::format("{}{}", list.empty() ? "" : " | ", choice);
  if (!node.IsScalar()) {
    context.Error(node, fmt::format("{} must be {}", what, list));
    return std::nullopt;
  }
  for (std::string_view choice : choices) {
    if (node.Scalar() == choice) return node.Scalar();
  }
  context.Error(node, fmt::format("{} must be {}, not '{}'", what, list, node.Scalar()));
  return std::nullopt;
}

std::string PeekScalar(const YAML::Node& map, std::string_view key) {
  if (!map.IsMap()) return {};
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key && it->second.IsScalar())
      return it->second.Scalar();
  }
  return {};
}

std::filesystem::path ResolveBeside(const std::filesystem::path& file, const std::string& written) {
  std::filesystem::path path(written);
  if (path.is_relative()) path = file.parent_path() / path;
  return std::filesystem::absolute(path).lexically_normal();
}

}  // namespace roboflow::scenario::detail
