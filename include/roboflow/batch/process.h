#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// Worker processes of a batch: fork + exec (or fork + a function of this
// program, a ChildMain), each in its own process group with its
// own working folder and log, ended by the batch's wall-clock limit.
namespace roboflow::batch {

// What a child runs instead of exec'ing argv[0]: a function of this very
// program, called in the forked child with the spec's argv; its return value
// is the child's exit code. The child is a fork of the caller, so it starts
// with every shared library already loaded.
using ChildMain = std::function<int(const std::vector<std::string>& argv)>;

struct ProcessSpec {
  // A constructor, not an aggregate, so that {argv, cwd, log} keeps meaning
  // "no memory limit" without warnings about the field it leaves out.
  ProcessSpec(std::vector<std::string> argv_, std::filesystem::path cwd_, std::filesystem::path log_,
              std::optional<double> memory_limit_mb_ = std::nullopt)
      : argv(std::move(argv_)),
        cwd(std::move(cwd_)),
        log(std::move(log_)),
        memory_limit_mb(memory_limit_mb_) {}

  std::vector<std::string> argv;  // argv[0] is the executable's path
  std::filesystem::path cwd;      // must exist
  std::filesystem::path log;      // stdout and stderr, created or truncated
  // The child's address space limit (RLIMIT_AS), MB; none when empty. An
  // allocation past it fails in the child (std::bad_alloc, or NULL from
  // malloc), which the child reports in its own way.
  std::optional<double> memory_limit_mb;
};

// SIGTERM, SIGINT or SIGHUP: what stops a batch (docs/batch.md), sent to
// the coordinator or, by a scheduler cancelling a task, to every process.
bool IsTerminationSignal(int signal_number);

struct ProcessExit {
  int tag = 0;  // as given to Start
  std::optional<int> exit_code;
  std::optional<int> signal;
  bool timed_out = false;   // killed by the pool at its deadline
  double wall_time = 0.0;   // seconds
  double max_rss_mb = 0.0;  // peak resident memory of the child (wait4's ru_maxrss), MB
};

// Runs processes concurrently. Each child gets stdin from /dev/null, its own
// process group (so a timeout kills whatever it started, and a Ctrl-C on the
// terminal reaches only the coordinator), and PR_SET_PDEATHSIG so that it
// dies with the coordinator instead of running on as an orphan.
//
// SIGCHLD is blocked on the calling thread while the pool exists and waited
// for with sigtimedwait; use one pool per thread, from the thread that made it.
// So are SIGTERM, SIGINT and SIGHUP: one that arrives ends the current Wait
// and is kept in interrupted(), so the caller can stop its workers and keep
// what they finished instead of dying in the middle of writing a record.
// Children start with an empty signal mask and default dispositions.
class ProcessPool {
 public:
  // `timeout_s`: wall-clock limit per process; none when empty.
  explicit ProcessPool(std::optional<double> timeout_s);
  ~ProcessPool();  // kills the process group of every child still running and reaps it
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  // Starts a process; returns an error message when it could not be forked
  // (a failing exec shows as exit code 127 with the reason in the log).
  // With `child_main`, the child calls it with spec.argv instead of
  // exec'ing argv[0]. Only for a caller with one thread: a fork of a
  // threaded process may inherit a lock another thread held, which exec
  // would have dropped.
  std::optional<std::string> Start(int tag, const ProcessSpec& spec, const ChildMain& child_main = {});

  // Waits until at least one child has ended or `max_wait` has passed;
  // returns the children that ended, in no particular order.
  std::vector<ProcessExit> Wait(std::chrono::milliseconds max_wait);

  std::size_t running() const { return children_.size(); }
  // The tags of the children still running.
  std::vector<int> running_tags() const;
  // The termination signal that arrived during a Wait, if one did.
  std::optional<int> interrupted() const { return interrupted_; }
  // Kills every child's process group and reaps them (nothing is returned
  // for them: they did not finish).
  void KillAll();

 private:
  struct Child {
    pid_t pid = 0;
    int tag = 0;
    std::chrono::steady_clock::time_point start;
    bool killed = false;
  };
  std::vector<ProcessExit> Reap();
  void KillOverdue();

  std::optional<double> timeout_s_;
  std::vector<Child> children_;
  sigset_t old_mask_{};
  std::optional<int> interrupted_;
};

}  // namespace roboflow::batch
