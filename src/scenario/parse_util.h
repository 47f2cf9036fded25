#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "roboflow/core/diagnostics.h"
#include "roboflow/yaml/reader.h"

// Reading helpers shared by the scenario, demo and suite parsers (internal to
// the module).
namespace roboflow::scenario::detail {

// Checks that `root` is a mapping whose first key is `kind_key` with the
// supported version 1. Problems are reported under rule `version` (or the
// context's rule when the file is not a mapping). Returns false if parsing
// should stop.
bool CheckKindAndVersion(const YAML::Node& root, const yaml::Context& context, std::string_view kind_key,
                         std::string_view noun);

// "12:5", for messages that point back at another place in the same file.
std::string LineColumn(const core::SourceLocation& location);

// A string matching [a-z][a-z0-9_]*.
// A name, or a furniture part "cabinet.drawer_1" (a place: a surface or
// container).
std::optional<std::string> ReadPlaceName(const YAML::Node& node, const yaml::Context& context,
                                         std::string_view what);
std::optional<std::string> ReadName(const YAML::Node& node, const yaml::Context& context,
                                    std::string_view what);
// A number > 0.
std::optional<double> ReadPositive(const YAML::Node& node, const yaml::Context& context,
                                   std::string_view what);

// The largest length a scenario may give (a size, radius, height or
// thickness), m: far beyond any room, and small enough that everything
// derived from it (positions, volumes, masses) stays finite.
inline constexpr double kMaxLength = 50.0;

// A length: positive and at most kMaxLength.
std::optional<double> ReadLength(const YAML::Node& node, const yaml::Context& context, std::string_view what);
// A number in [low, high]; `unit` is appended to the range in the message.
std::optional<double> ReadInRange(const YAML::Node& node, const yaml::Context& context, std::string_view what,
                                  double low, double high, std::string_view unit);
// A scalar that must be one of `choices` (listed in the message otherwise).
std::optional<std::string> ReadChoice(const YAML::Node& node, const yaml::Context& context,
                                      std::string_view what, std::initializer_list<std::string_view> choices);

// The value of `name` in a mapping if it is a scalar, for naming an item in
// messages before it is read ("object 'b1'"); empty otherwise.
std::string PeekScalar(const YAML::Node& map, std::string_view key);

// `written` relative to the folder of `file`, made absolute and normal.
std::filesystem::path ResolveBeside(const std::filesystem::path& file, const std::string& written);

}  // namespace roboflow::scenario::detail
