#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "roboflow/core/diagnostics.h"

// Located, strict YAML reading shared by every file format of the project:
// syntax errors and duplicate mapping keys are rejected (yaml-cpp keeps
// duplicates silently), every diagnostic carries FILE:LINE:COL, numbers must be
// plain scalars and strings may be quoted or plain.
namespace roboflow::yaml {

// Where a diagnostic about a node of a file goes, and under which rule id.
struct Context {
  std::string file;
  core::DiagnosticSink* sink = nullptr;
  std::string rule = "syntax";  // rule for type and key errors

  core::SourceLocation Where(const YAML::Node& node) const;
  void Error(const YAML::Node& node, std::string message) const;
  void Error(const YAML::Node& node, std::string rule_id, std::string message) const;
};

// Parses `text` as the contents of `file`. Reports YAML syntax errors (rule
// `syntax_rule`) and duplicate keys anywhere in the document. Returns nullopt
// if either was found.
std::optional<YAML::Node> ParseText(std::string_view text, const std::string& file,
                                    core::DiagnosticSink& sink, std::string_view syntax_rule = "syntax");
// Reads and parses a file; an unreadable file is one diagnostic at FILE.
std::optional<YAML::Node> ParseFile(const std::filesystem::path& file, core::DiagnosticSink& sink,
                                    std::string_view syntax_rule = "syntax");

// Typed scalar reads: report a located error and return nullopt on a wrong type.
std::optional<std::string> ReadString(const YAML::Node& node, const Context& context, std::string_view what);
std::optional<double> ReadDouble(const YAML::Node& node, const Context& context, std::string_view what);
std::optional<long long> ReadInt(const YAML::Node& node, const Context& context, std::string_view what);
std::optional<bool> ReadBool(const YAML::Node& node, const Context& context, std::string_view what);
// A sequence of exactly `count` numbers (count < 0: any length >= 1).
std::optional<std::vector<double>> ReadDoubles(const YAML::Node& node, const Context& context,
                                               std::string_view what, int count);
template <size_t N>
std::optional<std::array<double, N>> ReadArray(const YAML::Node& node, const Context& context,
                                               std::string_view what) {
  auto values = ReadDoubles(node, context, what, static_cast<int>(N));
  if (!values) return std::nullopt;
  std::array<double, N> array{};
  for (size_t i = 0; i < N; ++i) array[i] = (*values)[i];
  return array;
}

// What a node is, for "must be X, not Y" messages: "a mapping", "a
// sequence", "nothing" (null or absent) or the scalar quoted ('3').
std::string Describe(const YAML::Node& node);

// One of YAML 1.1's boolean words as written in lowercase: y n yes no on off
// true false. The program format refuses them as names (YAML 1.1 libraries
// read them as booleans); writers quote them in any letter case.
bool IsYaml11Boolean(std::string_view word);

// A name matching [a-z][a-z0-9_]*.
bool IsIdentifier(std::string_view name);

// Reads one mapping with a known set of keys. Keys that are never asked for
// are reported as unknown by Finish() (or the destructor does nothing: call
// Finish explicitly), so a misspelt key is never silently ignored.
class MapReader {
 public:
  // Reports an error if `node` is not a mapping; then ok() is false.
  MapReader(const YAML::Node& node, const Context& context, std::string what);

  bool ok() const { return ok_; }
  const YAML::Node& node() const { return node_; }
  // The value of `key`, or an error "missing key" at the mapping.
  std::optional<YAML::Node> Required(std::string_view key);
  // The value of `key` if present.
  std::optional<YAML::Node> Optional(std::string_view key);
  bool Has(std::string_view key) const;
  // The key node itself (for locations), if present.
  std::optional<YAML::Node> KeyNode(std::string_view key) const;
  // Reports each key not asked for as "unknown key 'k' in <what>" with the
  // allowed keys listed.
  void Finish();

 private:
  YAML::Node node_;
  Context context_;
  std::string what_;
  bool ok_ = false;
  std::set<std::string, std::less<>> asked_;
};

}  // namespace roboflow::yaml
