// Running a program (usually the built `roboflow`) as a child process from a
// test, so that exit codes, signals and the two output streams are the real
// ones. One runner for every end-to-end test of the command line.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace roboflow::test_support {

// What the process did. exit_code is -1 and signal the signal's number when a
// signal ended it.
struct Ran {
  int exit_code = -1;
  int signal = 0;
  std::string out;
  std::string err;
};

struct ProcessOptions {
  std::filesystem::path directory;                 // working directory; empty: the test's own
  std::map<std::string, std::string> environment;  // set on top of the test's environment
  std::vector<std::string> unset;                  // names removed from it
};
// Options that only set the working directory.
inline ProcessOptions InDirectory(std::filesystem::path directory) {
  ProcessOptions options;
  options.directory = std::move(directory);
  return options;
}

// A child started by Spawn; stdin is /dev/null, stdout and stderr go to
// files read back by Wait.
struct Spawned {
  pid_t pid = -1;
  std::filesystem::path capture;  // folder of stdout.txt and stderr.txt
};

// `argv[0]` is the program's path (no PATH search). Fails the running test
// (and returns pid -1) when the process cannot be started.
Spawned Spawn(const std::vector<std::string>& argv, const ProcessOptions& options = {});
// Waits for the child, reads what it wrote and removes the capture folder.
Ran Wait(const Spawned& child);
Ran Run(const std::vector<std::string>& argv, const ProcessOptions& options = {});

// The words of a command line split at spaces: tests write `roboflow`
// arguments as one string (no quoting: no argument of theirs has a space).
std::vector<std::string> Words(std::string_view arguments);

// The built `roboflow` binary (ROBOFLOW_BINARY, defined for the test
// executables that link roboflow::test_support) run with `arguments`.
std::filesystem::path RoboflowBinary();
Ran RunRoboflow(std::string_view arguments, const ProcessOptions& options = {});
// The same with the arguments as words (paths that may hold spaces).
Ran RunRoboflow(const std::vector<std::string>& arguments, const ProcessOptions& options = {});

}  // namespace roboflow::test_support
