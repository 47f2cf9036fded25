#pragma once

// Shared by the batch tests: a scratch folder per test and a small suite of
// valid programs and scenarios to expand and run.

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roboflow/test_support/temp_dir.h"

namespace roboflow::batch::testing {

inline std::string ReadText(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) lines.push_back(line);
  return lines;
}

using Scratch = test_support::TempDir;
using test_support::ActionFileText;

// look -> pick -> (success: done | otherwise: stuck); its first outputs
// reach `done`, its last ones `stuck`.
inline constexpr const char* kProgram = R"(roboflow: 1
name: pick_block
main: main
imports: [helpers.flow.yaml]
graphs:
  main:
    start: look
    nodes:
      look:
        look_at: {pan: 0.0, tilt: 0.9}
        next: pick
      pick:
        manipulate: {action: pick_block}
        outputs: {success: done, not_found: stuck, unreachable: stuck, failure: stuck}
      done: success
      stuck: failure
)";

inline constexpr const char* kHelpers = R"(roboflow: 1
name: helpers
main: glance
graphs:
  glance:
    start: look
    nodes:
      look:
        look_at: {pan: 0.3, tilt: 0.5}
        next: done
      done: success
)";

inline std::string ScenarioText(const std::string& name, bool expect) {
  std::string text = "roboflow_scenario: 1\nname: " + name +
                     "\nseed: 0\nrobot:\n  base: [0.0, 0.0, 0.0]\n  torso: 0.2\n  arms: untucked\n"
                     "  head: [0.0, 0.75]\nworld:\n  furniture:\n"
                     "    - {type: table, name: table_1, pos: [0.85, 0.0], size: [0.6, 1.2, 0.74]}\n"
                     "  objects:\n"
                     "    - {type: block, name: b1, surface: table_1, at: [-0.12, 0.10], size: [0.05, 0.05, "
                     "0.05], color: red}\n"
                     "    - {type: box, name: bin, surface: table_1, at: [0.02, -0.32], size: [0.22, 0.30, "
                     "0.12], color: blue}\n"
                     "locations:\n  table_1: [0.0, 0.0, 0.0]\ngoal:\n  - {inside: [b1, bin]}\n";
  if (expect) text += "expect: {program: success, goal: pass}\n";
  return text;
}

// suite.suite.yaml with two entries: pick_block on scenarios/*.scenario.yaml
// (a, b, c) x seeds 0..1, then pick_block on a with a two-value sweep: 8 jobs.
inline std::filesystem::path WriteSuite(const Scratch& dir) {
  dir.Write("programs/pick_block.flow.yaml", kProgram);
  dir.Write("programs/helpers.flow.yaml", kHelpers);
  dir.Write("programs/actions/pick_block.action.yaml", ActionFileText("pick_block"));
  dir.Write("scenarios/a.scenario.yaml", ScenarioText("a", true));
  dir.Write("scenarios/b.scenario.yaml", ScenarioText("b", true));
  dir.Write("scenarios/c.scenario.yaml", ScenarioText("c", false));
  return dir.Write("suite.suite.yaml", R"(roboflow_suite: 1
name: small
entries:
  - program: programs/pick_block.flow.yaml
    scenarios: [scenarios/*.scenario.yaml]
    seeds: 2
  - program: programs/pick_block.flow.yaml
    scenarios: [scenarios/a.scenario.yaml]
    seeds: [5]
    sweep: {similarity: [0.05, 0.1]}
)");
}

inline constexpr int kSuiteJobs = 8;

// Every reference a browser would follow out of the page. A plain scan: a
// std::regex recurses per character and overflows the stack on the
// megabytes of an embedded image.
inline std::vector<std::string> ExternalReferences(const std::string& html) {
  std::vector<std::string> found;
  std::string lower = html;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string attribute : {"src", "href", "action", "poster", "data"}) {
    for (size_t at = lower.find(attribute); at != std::string::npos; at = lower.find(attribute, at + 1)) {
      const bool starts_word =
          at == 0 || lower[at - 1] == ' ' || lower[at - 1] == ':' || lower[at - 1] == '\n';
      size_t next = at + attribute.size();
      while (next < lower.size() && lower[next] == ' ') ++next;
      if (!starts_word || next >= lower.size() || lower[next] != '=') continue;
      ++next;
      while (next < lower.size() && lower[next] == ' ') ++next;
      if (next >= lower.size() || (lower[next] != '"' && lower[next] != '\'')) {
        found.push_back(html.substr(at, 40));  // an unquoted value
        continue;
      }
      const size_t end = lower.find(lower[next], next + 1);
      const std::string target = html.substr(next + 1, end == std::string::npos ? 40 : end - next - 1);
      if (!target.starts_with("#") && !target.starts_with("data:")) found.push_back(html.substr(at, 80));
    }
  }
  for (const char* pattern :
       {"<link", "<script", "@import", "url(", "<iframe", "<object", "<embed", "<!doctype svg"})
    if (lower.find(pattern) != std::string::npos) found.push_back(pattern);
  return found;
}

// Every reference of the page that a browser could not follow offline from
// `base` (the page's folder): ones with a scheme or an absolute path, and
// relative ones (percent-decoded, fragment dropped) naming no file; plus
// what ExternalReferences flags besides links (scripts, styles, frames).
inline std::vector<std::string> UnresolvedReferences(const std::string& html,
                                                     const std::filesystem::path& base,
                                                     bool scripts_allowed = false) {
  std::vector<std::string> unresolved;
  for (const std::string& found : ExternalReferences(html)) {
    const size_t quote = found.find_first_of("\"'");
    if (quote == std::string::npos) {
      if (!(scripts_allowed && found == "<script")) unresolved.push_back(found);
      continue;
    }
    std::string target = found.substr(quote + 1);
    if (const size_t end = target.find(found[quote]); end != std::string::npos) target.resize(end);
    if (const size_t hash = target.find('#'); hash != std::string::npos) target.resize(hash);
    std::string decoded;
    for (size_t i = 0; i < target.size(); ++i) {
      if (target[i] == '%' && i + 2 < target.size()) {
        decoded += static_cast<char>(std::stoi(target.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        decoded += target[i];
      }
    }
    if (decoded.find("://") != std::string::npos || decoded.starts_with("/") ||
        decoded.find(':') != std::string::npos || !std::filesystem::exists(base / decoded)) {
      unresolved.push_back(found);
    }
  }
  return unresolved;
}

// A valid 8x6 RGB PNG (a red-to-blue gradient), for the report's thumbnails.
inline std::string SmallPng() {
  static const unsigned char kBytes[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00,
      0x00, 0x00, 0x08, 0x00, 0x00, 0x00, 0x06, 0x08, 0x02, 0x00, 0x00, 0x00, 0x71, 0x67, 0x48, 0xac, 0x00,
      0x00, 0x00, 0x5f, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x0d, 0xc9, 0x21, 0x01, 0x00, 0x41, 0x08, 0x45,
      0x41, 0x92, 0xa0, 0x09, 0xf1, 0x42, 0xa0, 0x37, 0xc9, 0x4f, 0x82, 0x26, 0x04, 0x21, 0xd0, 0x24, 0xba,
      0x1b, 0x3b, 0x66, 0x98, 0x63, 0x60, 0x0f, 0x13, 0x56, 0xd8, 0x60, 0x87, 0x99, 0x11, 0x4e, 0x40, 0x3c,
      0x42, 0x44, 0x11, 0x43, 0x1c, 0xf1, 0x47, 0x3a, 0x09, 0xf9, 0x48, 0x91, 0x45, 0x0e, 0x79, 0xe4, 0x1f,
      0x72, 0x04, 0x7a, 0x48, 0xa8, 0xd0, 0xa0, 0x43, 0x7f, 0xb4, 0xd3, 0xd0, 0x8f, 0x16, 0x5d, 0xf4, 0xd0,
      0x47, 0xff, 0xb1, 0xce, 0xc2, 0x3e, 0x56, 0x6c, 0xb1, 0xc3, 0x1e, 0xfb, 0x01, 0x15, 0x52, 0x31, 0xb1,
      0xe1, 0x68, 0x0d, 0x38, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
  };
  return std::string(reinterpret_cast<const char*>(kBytes), sizeof(kBytes));
}

}  // namespace roboflow::batch::testing
