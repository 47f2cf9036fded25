#pragma once

#include <functional>
#include <optional>
#include <string>

#include "roboflow/batch/job.h"

// What `roboflow batch` takes from Slurm's environment when it runs as a task
// of a job array (docs/batch.md, "On a cluster").
namespace roboflow::batch {

// Looks up an environment variable: its value, or nullptr when unset. The
// process's own is `std::getenv`; tests pass a map.
using EnvLookup = std::function<const char*(const char*)>;

// `--shard slurm`: task SLURM_ARRAY_TASK_ID of an array of
// SLURM_ARRAY_TASK_COUNT tasks numbered from SLURM_ARRAY_TASK_MIN is shard
// ID - MIN + 1 of COUNT. That holds only for a contiguous array
// (`--array=1-N` or `0-(N-1)`): with a step or a list of ids two tasks
// would run the same share and some share none, so when
// SLURM_ARRAY_TASK_MAX is set it must be MIN + COUNT - 1. A missing,
// non-numeric or inconsistent variable gives nullopt and `error`.
std::optional<Shard> ShardOfSlurmArrayTask(const EnvLookup& env, std::string& error);

// The default of `--jobs` inside a Slurm job: SLURM_CPUS_PER_TASK (the CPUs
// Slurm gave the task, `sbatch --cpus-per-task`), as a whole number from 1
// to `max_jobs`. nullopt with an empty `error` when the variable is unset;
// nullopt with `error` when it is set to anything else.
std::optional<int> JobsFromSlurmCpus(const EnvLookup& env, int max_jobs, std::string& error);

}  // namespace roboflow::batch
