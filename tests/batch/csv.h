#pragma once

// A strict RFC 4180 reader for checking summary.csv: fields separated by
// commas, records by CRLF, quoted fields with doubled quotes. Fails the
// test on anything else.

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace roboflow::batch::testing {

inline std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  size_t i = 0;
  bool at_field_start = true;
  while (i < text.size()) {
    if (at_field_start && text[i] == '"') {
      ++i;
      for (;;) {
        if (i >= text.size()) {
          ADD_FAILURE() << "unterminated quoted field";
          return rows;
        }
        if (text[i] == '"') {
          if (i + 1 < text.size() && text[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        field += text[i++];
      }
      at_field_start = false;
      if (i < text.size() && text[i] != ',' && text[i] != '\r') {
        ADD_FAILURE() << "text after a closing quote at byte " << i;
        return rows;
      }
      continue;
    }
    if (text[i] == ',') {
      row.push_back(field);
      field.clear();
      at_field_start = true;
      ++i;
    } else if (text[i] == '\r') {
      if (i + 1 >= text.size() || text[i + 1] != '\n') {
        ADD_FAILURE() << "CR without LF at byte " << i;
        return rows;
      }
      row.push_back(field);
      field.clear();
      rows.push_back(row);
      row.clear();
      at_field_start = true;
      i += 2;
    } else if (text[i] == '\n' || text[i] == '"') {
      ADD_FAILURE() << "bare LF or quote in an unquoted field at byte " << i;
      return rows;
    } else {
      field += text[i++];
      at_field_start = false;
    }
  }
  if (!row.empty() || !field.empty()) ADD_FAILURE() << "last record lacks its CRLF";
  return rows;
}

}  // namespace roboflow::batch::testing
