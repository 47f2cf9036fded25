#pragma once

namespace roboflow::core {

// Process exit codes of the `roboflow` command (shared contract, cli.md).
enum ExitCode : int {
  kExitOk = 0,           // success; for `run`: the job's status is ok
  kExitCheckFailed = 1,  // a check failed or a regression was found
  kExitBadCommandLine = 2,
  kExitBadInput = 3,  // an input file is invalid
  kExitInternalError = 4,
};

}  // namespace roboflow::core
