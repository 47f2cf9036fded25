// Waiting for other processes in the batch tests without sleeping: a wait
// wakes on the event itself (a process's exit through a pidfd, a change in a
// folder through inotify) and gives up only at a generous deadline, so the
// tests neither poll nor depend on how fast this machine is.
#pragma once

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

#include "fixture.h"

namespace roboflow::batch::testing {

// The deadline of every wait: far above what any event here takes, so that
// only a hang reaches it.
inline constexpr std::chrono::milliseconds kWaitDeadline{20000};

// Running and not a zombie (a zombie has exited; only its reaping is left).
inline bool Alive(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  const std::string stat = ReadText("/proc/" + std::to_string(pid) + "/stat");
  const size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

// A file descriptor closed when it goes out of scope.
class OwnedFd {
 public:
  explicit OwnedFd(int fd) : fd_(fd) {}
  ~OwnedFd() {
    if (fd_ >= 0) ::close(fd_);
  }
  OwnedFd(const OwnedFd&) = delete;
  OwnedFd& operator=(const OwnedFd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// Waits until `done()` holds, re-checking it whenever something changes in
// `folder` (created, written, renamed into, removed; not recursive) or, when
// `pid` is given, when that process exits. True when `done()` held before
// the deadline.
inline bool WaitForChange(const std::filesystem::path& folder, const std::function<bool()>& done,
                          pid_t pid = 0) {
  const OwnedFd changes(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC));
  // The watch is in place before the first check, so no change is missed.
  ::inotify_add_watch(changes.get(), folder.c_str(),
                      IN_CREATE | IN_MODIFY | IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE);
  const OwnedFd exited(pid > 0 ? static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)) : -1);
  bool watch_exit = exited.get() >= 0;
  const auto deadline = std::chrono::steady_clock::now() + kWaitDeadline;
  while (!done()) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd fds[2] = {{changes.get(), POLLIN, 0}, {exited.get(), POLLIN, 0}};
    ::poll(fds, watch_exit ? 2 : 1, static_cast<int>(left.count()));
    char events[4096];
    while (::read(changes.get(), events, sizeof events) > 0) {
    }
    // An exited process's pidfd stays readable: after one wake-up for the
    // exit, only folder changes can still make `done()` true.
    if (watch_exit && (fds[1].revents & POLLIN) != 0) watch_exit = false;
  }
  return true;
}

// Waits until process `pid` (any process, not only a child) has exited.
inline bool WaitForExit(pid_t pid) {
  const OwnedFd exited(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));
  if (exited.get() < 0) return !Alive(pid);  // already gone
  pollfd fd = {exited.get(), POLLIN, 0};
  ::poll(&fd, 1, static_cast<int>(kWaitDeadline.count()));
  return !Alive(pid);
}

}  // namespace roboflow::batch::testing
