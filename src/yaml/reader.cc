#include "roboflow/yaml/reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "roboflow/core/files.h"

namespace roboflow::yaml {
namespace {

// yaml-cpp marks are 0-based; diagnostics are 1-based.
core::SourceLocation LocationOf(const YAML::Mark& mark, const std::string& file) {
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

// Aliases make a YAML document a graph, not a tree: a small file can expand
// to exponentially many nodes. Walks stop after this many node visits.
constexpr long kMaxNodeVisits = 200000;

struct KeyCheck {
  const std::string& file;
  core::DiagnosticSink& sink;
  std::string_view rule;
  long visits = 0;
  bool duplicates = false;
};

// Returns false when the visit budget ran out.
bool ReportDuplicateKeys(const YAML::Node& node, KeyCheck& check) {
  if (++check.visits > kMaxNodeVisits) return false;
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar()) {
        const std::string key = it->first.Scalar();
        if (!seen.insert(key).second) {
          check.sink.Error(std::string(check.rule), fmt::format("duplicate key '{}'", key),
                           LocationOf(it->first.Mark(), check.file));
          check.duplicates = true;
        }
      }
      if (!ReportDuplicateKeys(it->second, check)) return false;
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& child : node) {
      if (!ReportDuplicateKeys(child, check)) return false;
    }
  }
  return true;
}

// A plain (unquoted) scalar: the only kind that may be read as a number or boolean.
bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "?"; }

}  // namespace

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", node.Scalar());
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "something else";
}

core::SourceLocation Context::Where(const YAML::Node& node) const { return LocationOf(node.Mark(), file); }

void Context::Error(const YAML::Node& node, std::string message) const {
  Error(node, rule, std::move(message));
}

void Context::Error(const YAML::Node& node, std::string rule_id, std::string message) const {
  sink->Error(std::move(rule_id), std::move(message), Where(node));
}

std::optional<YAML::Node> ParseText(std::string_view text, const std::string& file,
                                    core::DiagnosticSink& sink, std::string_view syntax_rule) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    sink.Error(std::string(syntax_rule), fmt::format("not valid YAML: {}", error.msg),
               LocationOf(error.mark, file));
    return std::nullopt;
  }
  KeyCheck check{file, sink, syntax_rule};
  if (!ReportDuplicateKeys(root, check)) {
    sink.Error(std::string(syntax_rule),
               fmt::format("document too large: its aliases expand to more than {} nodes", kMaxNodeVisits),
               LocationOf(root.Mark(), file));
    return std::nullopt;
  }
  if (check.duplicates) return std::nullopt;
  return root;
}

std::optional<YAML::Node> ParseFile(const std::filesystem::path& file, core::DiagnosticSink& sink,
                                    std::string_view syntax_rule) {
  const std::optional<std::string> text = core::ReadFile(file);
  if (!text) {
    sink.Error(std::string(syntax_rule), "cannot read file", {file.string(), 0, 0});
    return std::nullopt;
  }
  return ParseText(*text, file.string(), sink, syntax_rule);
}

std::optional<std::string> ReadString(const YAML::Node& node, const Context& context, std::string_view what) {
  if (!node.IsScalar()) {
    context.Error(node, fmt::format("{} must be a string, not {}", what, Describe(node)));
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<double> ReadDouble(const YAML::Node& node, const Context& context, std::string_view what) {
  if (IsPlainScalar(node)) {
    const std::string& text = node.Scalar();
    double value = 0.0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (!text.empty() && *begin == '+') ++begin;
    auto [ptr, error] = std::from_chars(begin, end, value);
    if (error == std::errc() && ptr == end && std::isfinite(value)) return value;
  }
  context.Error(node, fmt::format("{} must be a number, not {}", what, Describe(node)));
  return std::nullopt;
}

std::optional<long long> ReadInt(const YAML::Node& node, const Context& context, std::string_view what) {
  if (IsPlainScalar(node)) {
    const std::string& text = node.Scalar();
    long long value = 0;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error == std::errc() && ptr == text.data() + text.size()) return value;
  }
  context.Error(node, fmt::format("{} must be an integer, not {}", what, Describe(node)));
  return std::nullopt;
}

std::optional<bool> ReadBool(const YAML::Node& node, const Context& context, std::string_view what) {
  // Only the YAML 1.2 spellings: 'yes'/'on' mean different things in other libraries.
  if (IsPlainScalar(node)) {
    if (node.Scalar() == "true") return true;
    if (node.Scalar() == "false") return false;
  }
  context.Error(node, fmt::format("{} must be true or false, not {}", what, Describe(node)));
  return std::nullopt;
}

std::optional<std::vector<double>> ReadDoubles(const YAML::Node& node, const Context& context,
                                               std::string_view what, int count) {
  const bool size_ok =
      node.IsSequence() && (count < 0 ? node.size() >= 1 : node.size() == static_cast<size_t>(count));
  if (!size_ok) {
    const std::string expected = count < 0 ? "a list of numbers" : fmt::format("a list of {} numbers", count);
    context.Error(node, fmt::format("{} must be {}, not {}", what, expected, Describe(node)));
    return std::nullopt;
  }
  std::vector<double> values;
  for (const YAML::Node& item : node) {
    std::optional<double> value = ReadDouble(item, context, what);
    if (!value) return std::nullopt;
    values.push_back(*value);
  }
  return values;
}

bool IsYaml11Boolean(std::string_view word) {
  static constexpr std::array<std::string_view, 8> kWords = {"y",  "n",   "yes",  "no",
                                                             "on", "off", "true", "false"};
  return std::find(kWords.begin(), kWords.end(), word) != kWords.end();
}

bool IsIdentifier(std::string_view name) {
  if (name.empty() || name.front() < 'a' || name.front() > 'z') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

MapReader::MapReader(const YAML::Node& node, const Context& context, std::string what)
    : node_(node), context_(context), what_(std::move(what)) {
  ok_ = node.IsMap();
  if (!ok_) context_.Error(node, fmt::format("{} must be a mapping, not {}", what_, Describe(node)));
}

std::optional<YAML::Node> MapReader::Optional(std::string_view key) {
  asked_.emplace(key);
  if (!ok_) return std::nullopt;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return std::nullopt;
}

std::optional<YAML::Node> MapReader::Required(std::string_view key) {
  std::optional<YAML::Node> value = Optional(key);
  if (!value && ok_) context_.Error(node_, fmt::format("missing key '{}' in {}", key, what_));
  return value;
}

bool MapReader::Has(std::string_view key) const { return KeyNode(key).has_value(); }

std::optional<YAML::Node> MapReader::KeyNode(std::string_view key) const {
  if (!ok_) return std::nullopt;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
  }
  return std::nullopt;
}

void MapReader::Finish() {
  if (!ok_) return;
  std::string allowed;
  for (const std::string& key : asked_) allowed += (allowed.empty() ? "" : ", ") + key;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : Describe(it->first);
    if (!asked_.contains(key)) {
      context_.Error(it->first,
                     fmt::format("unknown key '{}' in {} (expected one of: {})", key, what_, allowed));
    }
  }
}

}  // namespace roboflow::yaml
