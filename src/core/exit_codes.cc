#include "roboflow/core/exit_codes.h"

#include <unistd.h>

#include <cstdlib>
#include <new>

#include <mujoco/mujoco.h>

namespace roboflow::core {
namespace {

// Nothing here may allocate: the heap just said no.
[[noreturn]] void OutOfMemory() {
  static constexpr char kMessage[] = "roboflow: out of memory\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
  ::_exit(kExitOutOfMemory);
}

void OnNewFailure() { OutOfMemory(); }

// As MuJoCo's own allocator: 64-byte aligned, the size padded to a multiple
// of 64 (aligned_alloc wants that); freed with mju_user_free.
void* MujocoMalloc(std::size_t size) {
  constexpr std::size_t kAlignment = 64;
  const std::size_t padded = (size + kAlignment - 1) / kAlignment * kAlignment;
  void* block = std::aligned_alloc(kAlignment, padded == 0 ? kAlignment : padded);
  if (block == nullptr) OutOfMemory();
  return block;
}

void MujocoFree(void* block) { std::free(block); }

}  // namespace

void ExitOnOutOfMemory() {
  std::set_new_handler(OnNewFailure);
  mju_user_malloc = MujocoMalloc;
  mju_user_free = MujocoFree;
}

}  // namespace roboflow::core
