// The shard and worker count of a Slurm job-array task, from the variables
// Slurm sets for it.

#include "roboflow/batch/slurm.h"

#include <charconv>
#include <cstring>

#include <fmt/format.h>

namespace roboflow::batch {
namespace {

// The same bound as `--shard K/N`.
constexpr long long kMaxShards = 100000;
// Slurm's task ids are 32-bit unsigned; the bound also keeps MIN + COUNT
// from overflowing.
constexpr long long kMaxTaskId = 4294967295;

// A whole decimal number, all of `text`; nullopt otherwise (also on overflow).
std::optional<long long> WholeNumber(const char* text) {
  long long value = 0;
  const char* end = text + std::strlen(text);
  const auto [stop, code] = std::from_chars(text, end, value);
  if (text == end || code != std::errc() || stop != end) return std::nullopt;
  return value;
}

}  // namespace

std::optional<Shard> ShardOfSlurmArrayTask(const EnvLookup& env, std::string& error) {
  const char* id_text = env("SLURM_ARRAY_TASK_ID");
  if (id_text == nullptr) {
    const char* job = env("SLURM_JOB_ID");
    error = job != nullptr
                ? fmt::format(
                      "--shard slurm: SLURM_ARRAY_TASK_ID is not set: Slurm job {} is not a job array "
                      "(submit it with sbatch --array=1-N, or give --shard K/N)",
                      job)
                : "--shard slurm: SLURM_ARRAY_TASK_ID is not set: this is not a Slurm job array task "
                  "(submit it with sbatch --array=1-N, or give --shard K/N)";
    return std::nullopt;
  }
  long long values[3] = {0, 0, 0};
  const char* names[3] = {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN"};
  for (int i = 0; i < 3; ++i) {
    const char* text = env(names[i]);
    if (text == nullptr) {
      error = fmt::format(
          "--shard slurm: {} is not set (SLURM_ARRAY_TASK_ID={}); Slurm sets it for every "
          "array task",
          names[i], id_text);
      return std::nullopt;
    }
    const std::optional<long long> value = WholeNumber(text);
    if (!value || *value < 0 || *value > kMaxTaskId) {
      error = fmt::format("--shard slurm: {}='{}' is not a whole number from 0 to {}", names[i], text,
                          kMaxTaskId);
      return std::nullopt;
    }
    values[i] = *value;
  }
  const auto [id, count, min] = values;
  if (count < 1 || count > kMaxShards) {
    error = fmt::format("--shard slurm: SLURM_ARRAY_TASK_COUNT={}: need 1 to {} tasks", count, kMaxShards);
    return std::nullopt;
  }
  if (const char* max_text = env("SLURM_ARRAY_TASK_MAX"); max_text != nullptr) {
    const std::optional<long long> max = WholeNumber(max_text);
    if (!max || *max != min + count - 1) {
      error = fmt::format(
          "--shard slurm: the array is not contiguous: SLURM_ARRAY_TASK_MIN={}, SLURM_ARRAY_TASK_MAX={} and "
          "SLURM_ARRAY_TASK_COUNT={} (a step or a list of ids would give two tasks one share); submit "
          "--array={}-{}, or give --shard K/N",
          min, max_text, count, min, min + count - 1);
      return std::nullopt;
    }
  }
  if (id < min || id > min + count - 1) {
    error = fmt::format(
        "--shard slurm: SLURM_ARRAY_TASK_ID={} is outside the array's ids {} to {} (SLURM_ARRAY_TASK_MIN={}, "
        "SLURM_ARRAY_TASK_COUNT={})",
        id, min, min + count - 1, min, count);
    return std::nullopt;
  }
  return Shard{static_cast<int>(id - min + 1), static_cast<int>(count)};
}

std::optional<int> JobsFromSlurmCpus(const EnvLookup& env, int max_jobs, std::string& error) {
  error.clear();
  const char* text = env("SLURM_CPUS_PER_TASK");
  if (text == nullptr) return std::nullopt;
  const std::optional<long long> cpus = WholeNumber(text);
  if (!cpus || *cpus < 1 || *cpus > max_jobs) {
    error = fmt::format(
        "SLURM_CPUS_PER_TASK='{}' (the default of --jobs in a Slurm job) is not a whole number from 1 to {}; "
        "give --jobs N",
        text, max_jobs);
    return std::nullopt;
  }
  return static_cast<int>(*cpus);
}

}  // namespace roboflow::batch
