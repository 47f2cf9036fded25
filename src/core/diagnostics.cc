#include "roboflow/core/diagnostics.h"

#include <algorithm>

#include <fmt/format.h>

namespace roboflow::core {

std::string Diagnostic::Format() const {
  const char* level = severity == Severity::kError ? "error" : "warning";
  std::string where = location.file.empty() ? std::string("<input>") : location.file;
  if (location.line > 0) {
    where += fmt::format(":{}:{}", location.line, std::max(location.column, 1));
  }
  return fmt::format("{}: {}[{}]: {}", where, level, rule, message);
}

void DiagnosticSink::Error(std::string rule, std::string message, SourceLocation location) {
  diagnostics_.push_back({Severity::kError, std::move(rule), std::move(message), std::move(location)});
}

void DiagnosticSink::Warning(std::string rule, std::string message, SourceLocation location) {
  diagnostics_.push_back({Severity::kWarning, std::move(rule), std::move(message), std::move(location)});
}

void DiagnosticSink::Add(Diagnostic diagnostic) { diagnostics_.push_back(std::move(diagnostic)); }

void DiagnosticSink::Append(const DiagnosticSink& other) {
  diagnostics_.insert(diagnostics_.end(), other.diagnostics_.begin(), other.diagnostics_.end());
}

bool DiagnosticSink::has_errors() const { return error_count() > 0; }

int DiagnosticSink::error_count() const {
  return static_cast<int>(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                                        [](const Diagnostic& d) { return d.severity == Severity::kError; }));
}

int DiagnosticSink::warning_count() const { return static_cast<int>(diagnostics_.size()) - error_count(); }

std::string DiagnosticSink::FormatAll() const {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics_) {
    text += diagnostic.Format();
    text += '\n';
  }
  return text;
}

namespace {
std::string JoinFormatted(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (!text.empty()) text += '\n';
    text += diagnostic.Format();
  }
  return text;
}
}  // namespace

InputError::InputError(Diagnostic diagnostic)
    : diagnostics_{std::move(diagnostic)}, text_(JoinFormatted(diagnostics_)) {}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : diagnostics_(std::move(diagnostics)), text_(JoinFormatted(diagnostics_)) {}

}  // namespace roboflow::core
