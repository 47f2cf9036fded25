#include "roboflow/core/heap.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace roboflow::core {
namespace {

// Resident bytes of this process (/proc/self/statm).
long ResidentBytes() {
  char text[128] = {};
  const int file = ::open("/proc/self/statm", O_RDONLY);
  EXPECT_GE(file, 0);
  const ssize_t read = ::read(file, text, sizeof(text) - 1);
  ::close(file);
  EXPECT_GT(read, 0);
  long size = 0, resident = 0;
  EXPECT_EQ(std::sscanf(text, "%ld %ld", &size, &resident), 2);
  return resident * ::sysconf(_SC_PAGESIZE);
}

// Blocks freed in the middle of the heap stay resident until
// ReturnFreeHeapPages gives their pages back; live blocks keep their bytes.
TEST(HeapTest, FreedMiddleOfTheHeapGoesBackAndLiveBlocksKeepTheirBytes) {
  constexpr std::size_t kBlock = 32 * 1024;  // below malloc's mmap threshold: heap blocks
  constexpr int kBlocks = 640;               // 20 MB
  std::vector<char*> blocks;
  for (int i = 0; i < kBlocks; ++i) {
    auto* block = static_cast<char*>(std::malloc(kBlock));
    ASSERT_NE(block, nullptr);
    std::memset(block, i % 251 + 1, kBlock);
    blocks.push_back(block);
  }
  // The last block stays: the freed ones are below it, not at the heap's top
  // (which free() itself gives back).
  for (int i = 0; i + 1 < kBlocks; ++i) std::free(blocks[static_cast<std::size_t>(i)]);
  const long before = ResidentBytes();
  ReturnFreeHeapPages();
  const long after = ResidentBytes();
  EXPECT_GT(before - after, 15L << 20) << "before " << before << " after " << after;
  char* kept = blocks.back();
  for (std::size_t k = 0; k < kBlock; ++k)
    ASSERT_EQ(kept[k], static_cast<char>((kBlocks - 1) % 251 + 1)) << k;
  std::free(kept);
}

}  // namespace
}  // namespace roboflow::core
