#include "roboflow/yaml/writer.h"

#include <nlohmann/json.hpp>

#include "roboflow/yaml/reader.h"

namespace roboflow::yaml {
namespace {

bool IsAsciiLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool IsAsciiDigit(char c) { return c >= '0' && c <= '9'; }

bool CanBePlain(std::string_view text) {
  if (text.empty()) return false;
  const bool starts_right =
      IsAsciiLetter(text[0]) || text[0] == '_' || (text.size() > 1 && text[0] == '.' && text[1] == '.');
  if (!starts_right) return false;
  for (char c : text) {
    if (!(IsAsciiLetter(c) || IsAsciiDigit(c) || c == '_' || c == '.' || c == '/' || c == '-')) return false;
  }
  std::string lower(text);
  for (char& c : lower) c = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  // Besides the booleans, null, and nan (a number to some readers).
  return !IsYaml11Boolean(lower) && lower != "null" && lower != "nan";
}

}  // namespace

std::string PlainScalar(std::string_view text) {
  return CanBePlain(text) ? std::string(text) : nlohmann::json(std::string(text)).dump();
}

}  // namespace roboflow::yaml
