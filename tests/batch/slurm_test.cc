#include "roboflow/batch/slurm.h"

#include <map>

#include <gtest/gtest.h>

namespace roboflow::batch {
namespace {

using Variables = std::map<std::string, std::string>;

// The environment of a task as Slurm sets it, from `sbatch --array=MIN-MAX`.
Variables ArrayTask(int id, int min, int max) {
  return {{"SLURM_JOB_ID", "107"},
          {"SLURM_ARRAY_JOB_ID", "105"},
          {"SLURM_ARRAY_TASK_ID", std::to_string(id)},
          {"SLURM_ARRAY_TASK_MIN", std::to_string(min)},
          {"SLURM_ARRAY_TASK_MAX", std::to_string(max)},
          {"SLURM_ARRAY_TASK_COUNT", std::to_string(max - min + 1)},
          {"SLURM_ARRAY_TASK_STEP", "1"}};
}

EnvLookup Lookup(const Variables& variables) {
  return [&variables](const char* name) -> const char* {
    const auto found = variables.find(name);
    return found == variables.end() ? nullptr : found->second.c_str();
  };
}

std::string ShardError(const Variables& variables) {
  std::string error;
  EXPECT_FALSE(ShardOfSlurmArrayTask(Lookup(variables), error));
  return error;
}

TEST(SlurmShardTest, TaskOfAnArrayFromOneIsItsShard) {
  for (int id = 1; id <= 3; ++id) {
    std::string error;
    const std::optional<Shard> shard = ShardOfSlurmArrayTask(Lookup(ArrayTask(id, 1, 3)), error);
    ASSERT_TRUE(shard) << error;
    EXPECT_EQ(shard->index, id);
    EXPECT_EQ(shard->count, 3);
  }
}

TEST(SlurmShardTest, ArrayFromZeroOrAnyIdCountsFromItsFirstTask) {
  std::string error;
  std::optional<Shard> shard = ShardOfSlurmArrayTask(Lookup(ArrayTask(0, 0, 3)), error);
  ASSERT_TRUE(shard) << error;
  EXPECT_EQ(shard->index, 1);
  EXPECT_EQ(shard->count, 4);
  shard = ShardOfSlurmArrayTask(Lookup(ArrayTask(12, 10, 12)), error);
  ASSERT_TRUE(shard) << error;
  EXPECT_EQ(shard->index, 3);
  EXPECT_EQ(shard->count, 3);
}

TEST(SlurmShardTest, WithoutSlurmMaxTheThreeVariablesSuffice) {
  Variables variables = ArrayTask(2, 1, 2);
  variables.erase("SLURM_ARRAY_TASK_MAX");
  variables.erase("SLURM_ARRAY_TASK_STEP");
  std::string error;
  const std::optional<Shard> shard = ShardOfSlurmArrayTask(Lookup(variables), error);
  ASSERT_TRUE(shard) << error;
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 2);
}

TEST(SlurmShardTest, OutsideAnArrayTaskSaysSo) {
  EXPECT_EQ(ShardError({}),
            "--shard slurm: SLURM_ARRAY_TASK_ID is not set: this is not a Slurm job array task (submit it "
            "with sbatch --array=1-N, or give --shard K/N)");
  EXPECT_EQ(ShardError({{"SLURM_JOB_ID", "42"}}),
            "--shard slurm: SLURM_ARRAY_TASK_ID is not set: Slurm job 42 is not a job array (submit it with "
            "sbatch --array=1-N, or give --shard K/N)");
}

TEST(SlurmShardTest, MissingOrMalformedVariablesAreNamed) {
  Variables variables = ArrayTask(2, 1, 3);
  variables.erase("SLURM_ARRAY_TASK_COUNT");
  EXPECT_EQ(ShardError(variables),
            "--shard slurm: SLURM_ARRAY_TASK_COUNT is not set (SLURM_ARRAY_TASK_ID=2); Slurm sets it for "
            "every array task");
  variables = ArrayTask(2, 1, 3);
  variables.erase("SLURM_ARRAY_TASK_MIN");
  EXPECT_EQ(ShardError(variables),
            "--shard slurm: SLURM_ARRAY_TASK_MIN is not set (SLURM_ARRAY_TASK_ID=2); Slurm sets it for "
            "every array task");
  for (const char* text : {"", "two", "2x", "-1", "1.5", "4294967296", "99999999999999999999"}) {
    variables = ArrayTask(2, 1, 3);
    variables["SLURM_ARRAY_TASK_ID"] = text;
    EXPECT_EQ(ShardError(variables), std::string("--shard slurm: SLURM_ARRAY_TASK_ID='") + text +
                                         "' is not a whole number from 0 to 4294967295");
  }
}

TEST(SlurmShardTest, InconsistentVariablesAreRefused) {
  Variables variables = ArrayTask(2, 1, 3);
  variables["SLURM_ARRAY_TASK_COUNT"] = "0";
  variables.erase("SLURM_ARRAY_TASK_MAX");
  EXPECT_EQ(ShardError(variables), "--shard slurm: SLURM_ARRAY_TASK_COUNT=0: need 1 to 100000 tasks");
  variables["SLURM_ARRAY_TASK_COUNT"] = "100001";
  EXPECT_EQ(ShardError(variables), "--shard slurm: SLURM_ARRAY_TASK_COUNT=100001: need 1 to 100000 tasks");

  EXPECT_EQ(
      ShardError(
          {{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}),
      "--shard slurm: SLURM_ARRAY_TASK_ID=4 is outside the array's ids 1 to 3 (SLURM_ARRAY_TASK_MIN=1, "
      "SLURM_ARRAY_TASK_COUNT=3)");
  variables = ArrayTask(0, 1, 3);
  EXPECT_EQ(ShardError(variables),
            "--shard slurm: SLURM_ARRAY_TASK_ID=0 is outside the array's ids 1 to 3 (SLURM_ARRAY_TASK_MIN=1, "
            "SLURM_ARRAY_TASK_COUNT=3)");
}

// `--array=1-9:2` (ids 1, 3, 5, 7, 9) or `--array=1,4,9`: ID - MIN + 1 would
// give task 5 share 5 of 5 and task 3 the share of a missing task 2.
TEST(SlurmShardTest, ArrayWithAStepOrAListIsRefused) {
  Variables variables = ArrayTask(3, 1, 9);
  variables["SLURM_ARRAY_TASK_COUNT"] = "5";
  variables["SLURM_ARRAY_TASK_STEP"] = "2";
  EXPECT_EQ(ShardError(variables),
            "--shard slurm: the array is not contiguous: SLURM_ARRAY_TASK_MIN=1, SLURM_ARRAY_TASK_MAX=9 and "
            "SLURM_ARRAY_TASK_COUNT=5 (a step or a list of ids would give two tasks one share); submit "
            "--array=1-5, or give --shard K/N");
  variables["SLURM_ARRAY_TASK_MAX"] = "nine";
  EXPECT_EQ(
      ShardError(variables),
      "--shard slurm: the array is not contiguous: SLURM_ARRAY_TASK_MIN=1, SLURM_ARRAY_TASK_MAX=nine and "
      "SLURM_ARRAY_TASK_COUNT=5 (a step or a list of ids would give two tasks one share); submit "
      "--array=1-5, or give --shard K/N");
}

TEST(SlurmCpusTest, CpusPerTaskIsTheDefaultWorkerCount) {
  std::string error = "stale";
  EXPECT_EQ(JobsFromSlurmCpus(Lookup({}), 1024, error), std::nullopt);
  EXPECT_EQ(error, "");
  EXPECT_EQ(JobsFromSlurmCpus(Lookup({{"SLURM_CPUS_PER_TASK", "4"}}), 1024, error), 4);
  EXPECT_EQ(error, "");
}

TEST(SlurmCpusTest, UnusableCpusPerTaskIsAnError) {
  for (const char* text : {"", "0", "-2", "four", "4(x2)", "1025"}) {
    std::string error;
    EXPECT_EQ(JobsFromSlurmCpus(Lookup({{"SLURM_CPUS_PER_TASK", text}}), 1024, error), std::nullopt) << text;
    EXPECT_EQ(error,
              std::string("SLURM_CPUS_PER_TASK='") + text +
                  "' (the default of --jobs in a Slurm job) is not a whole number from 1 to 1024; give "
                  "--jobs N");
  }
}

}  // namespace
}  // namespace roboflow::batch
