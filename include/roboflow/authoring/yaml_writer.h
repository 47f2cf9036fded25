#pragma once

#include <string>

#include "roboflow/lang/program.h"

namespace roboflow::authoring {

struct WrittenProgram {
  std::string text;   // the *.flow.yaml file
  std::string error;  // set (and text empty) when the program cannot be written as one file
  bool ok() const { return error.empty(); }
};

// Writes a program as its root *.flow.yaml file (language.md §2): the root
// file's graphs in order, `next:` for single-output nodes, `outputs:` in
// canonical order otherwise, numbers in their shortest exact form. Imported
// graphs are not written out: the files the root graphs call into are listed
// under `imports`, relative to Program::file, and `actions` is written when the
// action files are not in the default actions/ folder. Loading the text with
// lang::ParseProgram at Program::file gives back the same program.
WrittenProgram WriteProgramYaml(const lang::Program& program);

}  // namespace roboflow::authoring
