#pragma once

#include <string>
#include <string_view>

// Writing YAML text that every YAML reader reads back the same: shared by the
// writers of program and scenario files.
namespace roboflow::yaml {

// The scalar to write for `text`: `text` itself (plain) when no YAML reader
// can take it for anything but that string (it starts with a letter, '_' or
// "..", holds only ASCII letters, digits and _ . / -, and is not, in any
// letter case, one of YAML 1.1's booleans (IsYaml11Boolean), null or nan),
// else double-quoted with JSON escapes (a JSON string is a
// valid YAML double-quoted scalar).
std::string PlainScalar(std::string_view text);

}  // namespace roboflow::yaml
