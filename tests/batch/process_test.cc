#include "roboflow/batch/process.h"

#include <signal.h>

#include <chrono>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fixture.h"
#include "wait.h"

namespace roboflow::batch {
namespace {

using ::testing::HasSubstr;
using testing::Scratch;

ProcessSpec Shell(const Scratch& dir, const std::string& script, const std::string& log = "log.txt") {
  return {{"/bin/sh", "-c", script}, dir.path(), dir / log};
}

std::vector<ProcessExit> WaitAll(ProcessPool& pool) {
  std::vector<ProcessExit> all;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (pool.running() > 0 && std::chrono::steady_clock::now() < give_up) {
    for (const ProcessExit& exit : pool.Wait(std::chrono::milliseconds(100))) all.push_back(exit);
  }
  return all;
}

using testing::Alive;

TEST(ProcessPoolTest, ReportsExitCodesSignalsAndTags) {
  Scratch dir;
  ProcessPool pool(std::nullopt);
  ASSERT_FALSE(pool.Start(7, Shell(dir, "exit 3", "a.log")));
  ASSERT_FALSE(pool.Start(8, Shell(dir, "kill -SEGV $$", "b.log")));
  EXPECT_EQ(pool.running(), 2u);
  std::vector<ProcessExit> exits = WaitAll(pool);
  ASSERT_EQ(exits.size(), 2u);
  std::sort(exits.begin(), exits.end(), [](const auto& a, const auto& b) { return a.tag < b.tag; });
  EXPECT_EQ(exits[0].tag, 7);
  EXPECT_EQ(exits[0].exit_code, 3);
  EXPECT_FALSE(exits[0].signal);
  EXPECT_EQ(exits[1].tag, 8);
  EXPECT_EQ(exits[1].signal, SIGSEGV);
  EXPECT_FALSE(exits[1].exit_code);
  EXPECT_FALSE(exits[1].timed_out);
}

TEST(ProcessPoolTest, ChildRunsInItsFolderWithLogAndNoStdin) {
  Scratch dir;
  std::filesystem::create_directories(dir / "work");
  ProcessPool pool(std::nullopt);
  // `cat` ends at once: stdin is /dev/null, not the test's terminal or pipe.
  ASSERT_FALSE(pool.Start(
      0, {{"/bin/sh", "-c", "pwd; cat; echo to-stderr >&2; echo pgid $(cut -d\" \" -f5 /proc/$$/stat)"},
          dir / "work",
          dir / "work/worker.log"}));
  const std::vector<ProcessExit> exits = WaitAll(pool);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(exits[0].exit_code, 0);
  const std::string log = testing::ReadText(dir / "work/worker.log");
  EXPECT_THAT(log, HasSubstr((dir / "work").string() + "\n"));
  EXPECT_THAT(log, HasSubstr("to-stderr\n"));
  // Its own process group, so that a timeout can kill all it started.
  EXPECT_THAT(log, HasSubstr("pgid "));
  EXPECT_THAT(log, ::testing::Not(HasSubstr("pgid " + std::to_string(::getpgrp()) + "\n")));
}

TEST(ProcessPoolTest, AFailedExecIsExit127WithTheReasonInTheLog) {
  Scratch dir;
  ProcessPool pool(std::nullopt);
  ASSERT_FALSE(pool.Start(0, {{(dir / "no-such-worker").string()}, dir.path(), dir / "log.txt"}));
  const std::vector<ProcessExit> exits = WaitAll(pool);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(exits[0].exit_code, 127);
  EXPECT_EQ(testing::ReadText(dir / "log.txt"), "roboflow batch: cannot start worker: exec " +
                                                    (dir / "no-such-worker").string() +
                                                    ": No such file or directory\n");
}

TEST(ProcessPoolTest, ACreatableLogIsRequired) {
  Scratch dir;
  ProcessPool pool(std::nullopt);
  const std::optional<std::string> error = pool.Start(0, Shell(dir, "true", "missing/folder/log.txt"));
  ASSERT_TRUE(error);
  EXPECT_THAT(*error, HasSubstr("cannot create " + (dir / "missing/folder/log.txt").string()));
  EXPECT_EQ(pool.running(), 0u);
}

TEST(ProcessPoolTest, TimeoutKillsTheWholeProcessGroup) {
  Scratch dir;
  ProcessPool pool(0.3);
  // A grandchild in the same group, which must die with its parent.
  ASSERT_FALSE(pool.Start(0, Shell(dir, "sleep 30 & echo $! > grandchild.pid; sleep 30")));
  ASSERT_FALSE(pool.Start(1, Shell(dir, "exit 0", "quick.log")));
  const std::vector<ProcessExit> exits = WaitAll(pool);
  ASSERT_EQ(exits.size(), 2u);
  for (const ProcessExit& exit : exits) {
    if (exit.tag == 0) {
      EXPECT_TRUE(exit.timed_out);
      EXPECT_EQ(exit.signal, SIGKILL);
      EXPECT_GE(exit.wall_time, 0.3);
      EXPECT_LT(exit.wall_time, 20.0);
    } else {
      EXPECT_FALSE(exit.timed_out);
      EXPECT_EQ(exit.exit_code, 0);
    }
  }
  const pid_t grandchild = std::stoi(testing::ReadText(dir / "grandchild.pid"));
  // The kill is asynchronous for the grandchild; its reaping is init's.
  EXPECT_TRUE(testing::WaitForExit(grandchild));
}

TEST(ProcessPoolTest, DestructionKillsRunningChildren) {
  Scratch dir;
  pid_t pid = 0;
  {
    ProcessPool pool(std::nullopt);
    ASSERT_FALSE(pool.Start(0, Shell(dir, "echo $$ > child.pid; exec sleep 30")));
    ASSERT_TRUE(
        testing::WaitForChange(dir.path(), [&] { return !testing::ReadText(dir / "child.pid").empty(); }));
    pid = std::stoi(testing::ReadText(dir / "child.pid"));
    EXPECT_TRUE(Alive(pid));
  }
  EXPECT_FALSE(Alive(pid));  // killed and reaped by the destructor
}

}  // namespace
}  // namespace roboflow::batch
