#include "roboflow/batch/process.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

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
  EXPECT_GT(exits[0].max_rss_mb, 0.0);  // wait4's peak of the shell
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

ProcessSpec Forked(const Scratch& dir, const std::string& log) {
  return {{"/nonexistent/worker", "run", log}, dir.path(), dir / log};
}

TEST(ProcessPoolTest, AForkedChildRunsItsMainInItsFolderWithoutExec) {
  Scratch dir;
  std::filesystem::create_directories(dir / "work");
  // A descriptor without O_CLOEXEC: exec would keep it too, but a worker
  // must not hold the coordinator's files (its folder lock among them).
  const int inherited = ::open((dir / "coordinator.txt").c_str(), O_WRONLY | O_CREAT, 0644);
  ASSERT_GE(inherited, 0);
  const std::string parents_memory = "made by the parent " + std::to_string(::getpid());
  ProcessPool pool(std::nullopt);
  const ProcessSpec spec{{"/nonexistent/worker", "run", "x"}, dir / "work", dir / "work/worker.log"};
  const ChildMain main = [&](const std::vector<std::string>& argv) {
    char cwd[4096] = {};
    const bool in_folder = ::getcwd(cwd, sizeof cwd) != nullptr;
    std::printf("argv %s %s %s\n", argv[0].c_str(), argv[1].c_str(), argv[2].c_str());
    std::printf("%s\n", parents_memory.c_str());
    std::printf("cwd %s\n", in_folder ? cwd : "?");
    std::printf("own group %d\n", ::getpgrp() == ::getpid());
    std::printf("fd %s\n", ::fcntl(inherited, F_GETFD) == -1 ? "closed" : "open");
    std::fprintf(stderr, "to-stderr\n");
    std::printf("buffered, flushed at the end");
    return 5;
  };
  ASSERT_FALSE(pool.Start(3, spec, main));
  ::close(inherited);
  const std::vector<ProcessExit> exits = WaitAll(pool);
  ASSERT_EQ(exits.size(), 1u);
  EXPECT_EQ(exits[0].tag, 3);
  EXPECT_EQ(exits[0].exit_code, 5);
  EXPECT_FALSE(exits[0].signal);
  const std::string log = testing::ReadText(dir / "work/worker.log");
  EXPECT_THAT(log, HasSubstr("argv /nonexistent/worker run x\n"));  // no exec: argv[0] does not exist
  EXPECT_THAT(log, HasSubstr(parents_memory + "\n"));
  EXPECT_THAT(log, HasSubstr("cwd " + (dir / "work").string() + "\n"));
  EXPECT_THAT(log, HasSubstr("own group 1\n"));
  EXPECT_THAT(log, HasSubstr("fd closed\n"));
  EXPECT_THAT(log, HasSubstr("to-stderr\n"));
  EXPECT_THAT(log, HasSubstr("buffered, flushed at the end"));
}

TEST(ProcessPoolTest, ForkedChildrenCrashHangAndThrowAloneAndReportTheirPeakMemory) {
  Scratch dir;
  ProcessPool pool(1.0);
  ASSERT_FALSE(
      pool.Start(0, Forked(dir, "crash.log"), [](const std::vector<std::string>&) -> int { std::abort(); }));
  ASSERT_FALSE(pool.Start(1, Forked(dir, "hang.log"), [](const std::vector<std::string>&) -> int {
    for (;;) ::pause();
  }));
  ASSERT_FALSE(pool.Start(2, Forked(dir, "throw.log"), [](const std::vector<std::string>&) -> int {
    throw std::runtime_error("deliberate");
  }));
  ASSERT_FALSE(pool.Start(3, Forked(dir, "big.log"), [](const std::vector<std::string>&) {
    constexpr size_t kBytes = 96u << 20;
    // volatile: the compiler may not drop a buffer nobody reads.
    volatile char* memory = static_cast<volatile char*>(std::malloc(kBytes));
    if (memory == nullptr) return 9;
    for (size_t i = 0; i < kBytes; i += 4096) memory[i] = 1;  // resident, not only reserved
    const int sum = memory[kBytes / 2] + memory[kBytes - 4096];
    std::free(const_cast<char*>(memory));
    return sum == 2 ? 0 : 8;
  }));
  std::vector<ProcessExit> exits = WaitAll(pool);
  ASSERT_EQ(exits.size(), 4u);
  std::sort(exits.begin(), exits.end(), [](const auto& a, const auto& b) { return a.tag < b.tag; });
  EXPECT_EQ(exits[0].signal, SIGABRT);
  EXPECT_FALSE(exits[0].timed_out);
  EXPECT_TRUE(exits[1].timed_out);
  EXPECT_EQ(exits[1].signal, SIGKILL);
  EXPECT_EQ(exits[2].exit_code, 4);  // docs/cli.md: internal error
  EXPECT_EQ(testing::ReadText(dir / "throw.log"), "roboflow: internal error: deliberate\n");
  EXPECT_EQ(exits[3].exit_code, 0);
  EXPECT_FALSE(exits[3].timed_out);
  EXPECT_GE(exits[3].max_rss_mb, 96.0);
  EXPECT_LT(exits[0].max_rss_mb, exits[3].max_rss_mb);
}

}  // namespace
}  // namespace roboflow::batch
