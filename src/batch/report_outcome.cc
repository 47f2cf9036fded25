// What the report calls and colours each job's outcome.

#include <fmt/format.h>

#include "report_parts.h"

namespace roboflow::batch::report {

Outcome OutcomeOf(const record::RunRecord* record) {
  if (record == nullptr) return Outcome::kMissing;
  if (record->status != record::RunStatus::kOk) return Outcome::kBroken;
  const bool failed =
      record->result == scenario::ProgramResult::kFailure || record->goal == scenario::GoalResult::kFail;
  if (record->expected == false) return Outcome::kUnexpected;
  if (record->expected == true) return failed ? Outcome::kFailedAsExpected : Outcome::kOk;
  return failed ? Outcome::kUnexpected : Outcome::kOk;
}

std::string_view OutcomeClass(Outcome outcome) {
  switch (outcome) {
    case Outcome::kOk:
      return "ok";
    case Outcome::kFailedAsExpected:
      return "xfail";
    case Outcome::kUnexpected:
      return "unexpected";
    case Outcome::kBroken:
      return "broken";
    case Outcome::kMissing:
      return "missing";
  }
  return "missing";
}

std::string_view OutcomeCss() {
  // Green and red carry the verdict; an expected failure is a muted
  // blue-grey so that a suite of scenarios built to fail does not look red.
  return ".ok { background: #d4edda; } .xfail { background: #e3e8ef; color: #3d4a5c; } "
         ".unexpected { background: #f5c2c0; } .broken { background: #ffe08a; } "
         ".missing { background: #f4f4f4; color: #888; }\n";
}

std::string LegendHtml() {
  struct Entry {
    Outcome outcome;
    std::string_view text;
  };
  static constexpr Entry kEntries[] = {
      {Outcome::kOk, "ok: ended as its scenario expects (or succeeded, no <code>expect</code>)"},
      {Outcome::kFailedAsExpected, "failed as expected: the scenario is built to fail, and it did"},
      {Outcome::kUnexpected, "unexpected: not as expected, or failed without an <code>expect</code>"},
      {Outcome::kBroken, "crash, timeout or error: the job could not be checked"},
      {Outcome::kMissing, "no record yet"},
  };
  std::string html = "<ul class=\"legend\" id=\"legend\">\n";
  for (const Entry& entry : kEntries) {
    html += fmt::format("<li><span class=\"swatch {}\">&nbsp;</span> {}</li>\n", OutcomeClass(entry.outcome),
                        entry.text);
  }
  return html + "</ul>\n";
}

std::string Href(std::string_view relative) {
  std::string href;
  for (char c : relative) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isalnum(byte) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      href += c;
    } else {
      href += fmt::format("%{:02X}", byte);
    }
  }
  return href;
}

}  // namespace roboflow::batch::report
