#pragma once

#include <string>
#include <vector>

namespace roboflow::core {

// A place in an input file; line and column are 1-based, 0 when unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

enum class Severity { kError, kWarning };

// One finding about an input file, printed as
//   FILE:LINE:COL: error[RULE]: message
struct Diagnostic {
  Severity severity = Severity::kError;
  std::string rule;
  std::string message;
  SourceLocation location;

  std::string Format() const;
};

// Collects diagnostics so that one policy decides what happens to them: the
// CLI prints them, tests inspect them. Nothing is printed from library code.
class DiagnosticSink {
 public:
  void Error(std::string rule, std::string message, SourceLocation location);
  void Warning(std::string rule, std::string message, SourceLocation location);
  void Add(Diagnostic diagnostic);
  void Append(const DiagnosticSink& other);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  bool has_errors() const;
  int error_count() const;
  int warning_count() const;
  // Every diagnostic, one per line, in the order they were found.
  std::string FormatAll() const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

// Thrown inside a layer for bad user input; carries its diagnostics. Module
// boundaries catch it and return a status instead (see conventions).
class InputError : public std::exception {
 public:
  explicit InputError(Diagnostic diagnostic);
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const char* what() const noexcept override { return text_.c_str(); }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
  std::string text_;
};

}  // namespace roboflow::core
