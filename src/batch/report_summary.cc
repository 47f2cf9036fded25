// summary.csv, and a record's fields as text, as the summary and the
// report show them.

#include <array>

#include "report_parts.h"
#include "roboflow/batch/report.h"

namespace roboflow::batch {
namespace {

using record::RunRecord;

// A record field as the summary and the report show it: numbers in their
// shortest exact form, booleans true/false; nullopt for null.
using ColumnText = std::optional<std::string> (*)(const RunRecord&);

template <typename T>
std::optional<std::string> Decimal(const std::optional<T>& value) {
  return value ? std::optional<std::string>(std::to_string(*value)) : std::nullopt;
}
std::optional<std::string> Number(const std::optional<double>& value) {
  return value ? std::optional<std::string>(record::FormatNumber(*value)) : std::nullopt;
}

struct Column {
  std::string_view name;
  ColumnText text;
};

// The columns of summary.csv (kSummaryColumns), which the report's tables
// show too.
constexpr std::array<Column, kSummaryColumns.size()> kColumns = {{
    {"job", [](const RunRecord& r) -> std::optional<std::string> { return r.job; }},
    {"program", [](const RunRecord& r) -> std::optional<std::string> { return r.program; }},
    {"scenario", [](const RunRecord& r) -> std::optional<std::string> { return r.scenario; }},
    {"seed", [](const RunRecord& r) -> std::optional<std::string> { return std::to_string(r.seed); }},
    {"sweep_similarity", [](const RunRecord& r) { return Number(r.sweep.similarity); }},
    {"status",
     [](const RunRecord& r) -> std::optional<std::string> {
       return std::string(record::RunStatusName(r.status));
     }},
    {"result",
     [](const RunRecord& r) -> std::optional<std::string> {
       if (!r.result) return std::nullopt;
       return std::string(record::ResultName(*r.result));
     }},
    {"goal",
     [](const RunRecord& r) -> std::optional<std::string> {
       if (!r.goal) return std::nullopt;
       return std::string(record::GoalName(*r.goal));
     }},
    {"expected",
     [](const RunRecord& r) -> std::optional<std::string> {
       if (!r.expected) return std::nullopt;
       return *r.expected ? "true" : "false";
     }},
    {"transitions", [](const RunRecord& r) { return Decimal(r.transitions); }},
    {"sim_time", [](const RunRecord& r) { return Number(r.sim_time); }},
    {"wall_time", [](const RunRecord& r) { return Number(r.wall_time); }},
    {"steps", [](const RunRecord& r) { return Decimal(r.steps); }},
    {"error", [](const RunRecord& r) { return r.error; }},
    {"max_rss_mb", [](const RunRecord& r) { return Number(r.max_rss_mb); }},
    {"sweep_friction", [](const RunRecord& r) { return Number(r.sweep.friction); }},
    {"sweep_mass", [](const RunRecord& r) { return Number(r.sweep.mass); }},
    {"sweep_sensor_noise", [](const RunRecord& r) { return Number(r.sweep.sensor_noise); }},
}};

constexpr bool ColumnsAreTheSummarys() {
  for (size_t i = 0; i < kColumns.size(); ++i) {
    if (kColumns[i].name != kSummaryColumns[i]) return false;
  }
  return true;
}
static_assert(ColumnsAreTheSummarys(), "kColumns must list kSummaryColumns in order");

}  // namespace

namespace report {
std::string FieldText(const record::RunRecord& record, std::string_view column, std::string_view absent) {
  for (const Column& known : kColumns) {
    if (known.name == column) return known.text(record).value_or(std::string(absent));
  }
  return std::string(absent);
}
}  // namespace report

std::string CsvField(std::string_view text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' ' || text.front() == '\t' ||
                                        text.back() == '\t'));
  if (!quote) return std::string(text);
  std::string field = "\"";
  for (char c : text) {
    if (c == '"') field += '"';
    field += c;
  }
  field += '"';
  return field;
}

std::string SummaryCsv(const std::vector<Job>& jobs, const std::map<std::string, Record>& records) {
  std::string csv;
  for (size_t i = 0; i < kSummaryColumns.size(); ++i) {
    csv += (i == 0 ? "" : ",") + std::string(kSummaryColumns[i]);
  }
  csv += "\r\n";
  for (const Job& job : jobs) {
    auto found = records.find(job.id);
    if (found == records.end()) continue;
    const record::RunRecord record = record::FromJson(found->second).record;
    for (size_t i = 0; i < kColumns.size(); ++i) {
      csv += (i == 0 ? "" : ",") + CsvField(kColumns[i].text(record).value_or(""));
    }
    csv += "\r\n";
  }
  return csv;
}

std::string HtmlEscape(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string Base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string encoded;
  encoded.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned value = static_cast<unsigned char>(bytes[i]) << 16 |
                           static_cast<unsigned char>(bytes[i + 1]) << 8 |
                           static_cast<unsigned char>(bytes[i + 2]);
    encoded += kAlphabet[value >> 18 & 63];
    encoded += kAlphabet[value >> 12 & 63];
    encoded += kAlphabet[value >> 6 & 63];
    encoded += kAlphabet[value & 63];
  }
  if (i < bytes.size()) {
    unsigned value = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) value |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    encoded += kAlphabet[value >> 18 & 63];
    encoded += kAlphabet[value >> 12 & 63];
    encoded += i + 1 < bytes.size() ? kAlphabet[value >> 6 & 63] : '=';
    encoded += '=';
  }
  return encoded;
}

}  // namespace roboflow::batch
