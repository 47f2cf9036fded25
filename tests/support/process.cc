#include "roboflow/test_support/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

extern char** environ;

namespace roboflow::test_support {
namespace {

namespace fs = std::filesystem;

std::string ReadAndRemove(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  std::ostringstream text;
  text << stream.rdbuf();
  stream.close();
  std::error_code ignored;
  fs::remove(file, ignored);
  return text.str();
}

// A folder no other call (of this process or of a parallel test process)
// uses.
fs::path NewCaptureFolder() {
  static std::atomic<int> counter{0};
  const fs::path folder = fs::temp_directory_path() / ("roboflow_process_" + std::to_string(::getpid()) +
                                                       "_" + std::to_string(counter++));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The test's environment without `options.unset` and with
// `options.environment` set (replacing same-named entries).
std::vector<std::string> Environment(const ProcessOptions& options) {
  std::vector<std::string> entries;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string_view text(*entry);
    const std::string key(text.substr(0, text.find('=')));
    const bool unset = std::find(options.unset.begin(), options.unset.end(), key) != options.unset.end();
    if (!unset && !options.environment.contains(key)) entries.emplace_back(text);
  }
  for (const auto& [key, value] : options.environment) entries.push_back(key + "=" + value);
  return entries;
}

std::vector<char*> Pointers(std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (std::string& text : strings) pointers.push_back(text.data());
  pointers.push_back(nullptr);
  return pointers;
}

}  // namespace

Spawned Spawn(const std::vector<std::string>& argv, const ProcessOptions& options) {
  Spawned child;
  if (argv.empty()) {
    ADD_FAILURE() << "Spawn: no program given";
    return child;
  }
  child.capture = NewCaptureFolder();
  std::vector<std::string> arguments = argv;
  std::vector<std::string> environment = Environment(options);
  std::vector<char*> argv_pointers = Pointers(arguments);
  std::vector<char*> env_pointers = Pointers(environment);
  const std::string out = (child.capture / "stdout.txt").string();
  const std::string err = (child.capture / "stderr.txt").string();

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!options.directory.empty()) posix_spawn_file_actions_addchdir_np(&actions, options.directory.c_str());
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int error =
      posix_spawn(&child.pid, argv_pointers[0], &actions, nullptr, argv_pointers.data(), env_pointers.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    ADD_FAILURE() << "cannot start " << argv[0] << ": " << std::strerror(error);
    child.pid = -1;
  }
  return child;
}

Ran Wait(const Spawned& child) {
  Ran ran;
  if (child.pid > 0) {
    int status = 0;
    while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status)) ran.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) ran.signal = WTERMSIG(status);
  }
  ran.out = ReadAndRemove(child.capture / "stdout.txt");
  ran.err = ReadAndRemove(child.capture / "stderr.txt");
  std::error_code ignored;
  fs::remove_all(child.capture, ignored);
  return ran;
}

Ran Run(const std::vector<std::string>& argv, const ProcessOptions& options) {
  return Wait(Spawn(argv, options));
}

std::vector<std::string> Words(std::string_view arguments) {
  std::vector<std::string> words;
  size_t start = 0;
  while (start < arguments.size()) {
    const size_t end = std::min(arguments.find(' ', start), arguments.size());
    if (end > start) words.emplace_back(arguments.substr(start, end - start));
    start = end + 1;
  }
  return words;
}

fs::path RoboflowBinary() { return ROBOFLOW_BINARY; }

Ran RunRoboflow(std::string_view arguments, const ProcessOptions& options) {
  return RunRoboflow(Words(arguments), options);
}

Ran RunRoboflow(const std::vector<std::string>& arguments, const ProcessOptions& options) {
  std::vector<std::string> argv{RoboflowBinary().string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return Run(argv, options);
}

}  // namespace roboflow::test_support
