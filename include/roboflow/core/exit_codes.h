#pragma once

namespace roboflow::core {

// Process exit codes of the `roboflow` command (shared contract, cli.md).
enum ExitCode : int {
  kExitOk = 0,           // success; for `run`: the job's status is ok
  kExitCheckFailed = 1,  // a check failed or a regression was found
  kExitBadCommandLine = 2,
  kExitBadInput = 3,  // an input file is invalid
  kExitInternalError = 4,
  kExitOutOfMemory = 5,  // an allocation failed (e.g. past batch --memory-limit)
};

// Makes every failed allocation of this process (C++ new, MuJoCo's
// allocator) end it at once with a line on stderr and kExitOutOfMemory,
// instead of an exception some catch-all reports as an internal error or a
// NULL that crashes later. Call once, early in main.
void ExitOnOutOfMemory();

}  // namespace roboflow::core
