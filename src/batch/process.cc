#include "roboflow/batch/process.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iterator>

#include <fmt/format.h>

namespace roboflow::batch {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration duration) { return std::chrono::duration<double>(duration).count(); }

// Only async-signal-safe calls between fork and exec.
void WriteAll(int fd, const char* text) {
  size_t length = std::strlen(text);
  while (length > 0) {
    const ssize_t n = ::write(fd, text, length);
    if (n <= 0) return;
    text += n;
    length -= static_cast<size_t>(n);
  }
}

[[noreturn]] void ChildFail(int fd, const char* what, const char* path) {
  const int error = errno;
  WriteAll(fd, "roboflow batch: cannot start worker: ");
  WriteAll(fd, what);
  WriteAll(fd, " ");
  WriteAll(fd, path);
  WriteAll(fd, ": ");
  WriteAll(fd, strerror(error));  // not strictly async-signal-safe, but the child is single-threaded here
  WriteAll(fd, "\n");
  ::_exit(127);
}

constexpr int kTerminationSignals[] = {SIGTERM, SIGINT, SIGHUP};

sigset_t WaitedSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGCHLD);
  for (int signal : kTerminationSignals) sigaddset(&set, signal);
  return set;
}

}  // namespace

bool IsTerminationSignal(int signal_number) {
  return std::find(std::begin(kTerminationSignals), std::end(kTerminationSignals), signal_number) !=
         std::end(kTerminationSignals);
}

ProcessPool::ProcessPool(std::optional<double> timeout_s) : timeout_s_(timeout_s) {
  const sigset_t block = WaitedSignals();
  pthread_sigmask(SIG_BLOCK, &block, &old_mask_);
}

ProcessPool::~ProcessPool() {
  KillAll();
  pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
}

void ProcessPool::KillAll() {
  for (const Child& child : children_) ::kill(-child.pid, SIGKILL);
  for (const Child& child : children_) {
    int status = 0;
    while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  children_.clear();
}

std::vector<int> ProcessPool::running_tags() const {
  std::vector<int> tags;
  for (const Child& child : children_) tags.push_back(child.tag);
  return tags;
}

std::optional<std::string> ProcessPool::Start(int tag, const ProcessSpec& spec, const ChildMain& child_main) {
  if (spec.argv.empty()) return std::string("no worker command");
  // Everything the child needs is prepared before fork.
  std::vector<char*> argv;
  for (const std::string& argument : spec.argv) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  const std::string cwd = spec.cwd.string();
  const std::string log = spec.log.string();
  std::optional<double> memory_limit;  // bytes
  if (spec.memory_limit_mb) memory_limit = *spec.memory_limit_mb * 1024.0 * 1024.0;
  const pid_t parent = ::getpid();

  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) return fmt::format("cannot create {}: {}", log, std::strerror(errno));

  // A child that does not exec would otherwise write what the caller had
  // buffered into its log.
  if (child_main) std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(log_fd);
    return fmt::format("cannot fork a worker: {}", std::strerror(error));
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    // The coordinator may have died before prctl took effect.
    if (::getppid() != parent) ::_exit(127);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd < 0) ChildFail(STDERR_FILENO, "open", "/dev/null");
    ::dup2(null_fd, STDIN_FILENO);
    if (::chdir(cwd.c_str()) != 0) ChildFail(STDERR_FILENO, "chdir", cwd.c_str());
    if (memory_limit) {
      const rlimit limit{static_cast<rlim_t>(*memory_limit), static_cast<rlim_t>(*memory_limit)};
      if (::setrlimit(RLIMIT_AS, &limit) != 0) ChildFail(STDERR_FILENO, "setrlimit", "RLIMIT_AS");
    }
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (child_main) {
      // What exec would have closed (O_CLOEXEC): the coordinator's lock on
      // its folder, its pipes, the other workers' files.
      ::close_range(3, ~0U, 0);
      int code = 4;  // docs/cli.md: internal error
      try {
        code = child_main(spec.argv);
      } catch (const std::exception& error) {
        WriteAll(STDERR_FILENO, "roboflow: internal error: ");
        WriteAll(STDERR_FILENO, error.what());
        WriteAll(STDERR_FILENO, "\n");
      } catch (...) {
        WriteAll(STDERR_FILENO, "roboflow: internal error: unknown exception\n");
      }
      std::fflush(nullptr);
      // Not exit(): the coordinator's atexit handlers and static objects
      // are not the child's to run.
      ::_exit(code);
    }
    ::execv(argv[0], argv.data());
    ChildFail(STDERR_FILENO, "exec", argv[0]);
  }
  // Also from the parent, so that a kill of the group cannot race the
  // child's own setpgid.
  ::setpgid(pid, pid);
  ::close(log_fd);
  children_.push_back({pid, tag, Clock::now(), false});
  return std::nullopt;
}

void ProcessPool::KillOverdue() {
  if (!timeout_s_) return;
  const auto now = Clock::now();
  for (Child& child : children_) {
    if (!child.killed && Seconds(now - child.start) >= *timeout_s_) {
      ::kill(-child.pid, SIGKILL);
      child.killed = true;
    }
  }
}

std::vector<ProcessExit> ProcessPool::Reap() {
  std::vector<ProcessExit> ended;
  for (size_t i = 0; i < children_.size();) {
    const pid_t pid = children_[i].pid;
    // Look without reaping first: while the leader is a zombie its pid
    // cannot be reused, so killing its group cannot hit a stranger.
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) != 0 ||
        info.si_pid != pid) {
      ++i;
      continue;
    }
    // Whatever the worker left running in its group goes with it.
    ::kill(-pid, SIGKILL);
    int status = 0;
    rusage usage{};
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    ProcessExit exit;
    exit.tag = children_[i].tag;
    exit.max_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
    exit.wall_time = Seconds(Clock::now() - children_[i].start);
    exit.timed_out = children_[i].killed;
    if (WIFEXITED(status)) exit.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) exit.signal = WTERMSIG(status);
    ended.push_back(exit);
    children_.erase(children_.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return ended;
}

std::vector<ProcessExit> ProcessPool::Wait(std::chrono::milliseconds max_wait) {
  // A termination signal that came while the caller was busy is pending:
  // take it now, even when children ended and there is no wait below.
  sigset_t pending;
  if (::sigpending(&pending) == 0) {
    for (int signal : kTerminationSignals) {
      if (sigismember(&pending, signal) != 1) continue;
      sigset_t one;
      sigemptyset(&one);
      sigaddset(&one, signal);
      const timespec now{0, 0};
      if (::sigtimedwait(&one, nullptr, &now) == signal) interrupted_ = signal;
    }
  }
  std::vector<ProcessExit> ended = Reap();
  if (!ended.empty() || children_.empty()) return ended;
  auto wait = std::chrono::duration<double>(max_wait);
  if (timeout_s_) {
    const auto now = Clock::now();
    for (const Child& child : children_) {
      if (child.killed) continue;
      const auto left = std::chrono::duration<double>(*timeout_s_) - (now - child.start);
      wait = std::min(wait, std::chrono::duration<double>(std::max(left.count(), 0.0)));
    }
  }
  const auto nanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
  timespec timeout{static_cast<time_t>(nanoseconds / 1000000000),
                   static_cast<long>(nanoseconds % 1000000000)};
  const sigset_t set = WaitedSignals();
  const int signal = ::sigtimedwait(&set, nullptr, &timeout);
  if (signal > 0 && signal != SIGCHLD) interrupted_ = signal;
  KillOverdue();
  return Reap();
}

}  // namespace roboflow::batch
