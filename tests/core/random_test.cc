#include "roboflow/core/random.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace roboflow::core {
namespace {

// std::mt19937_64's outputs are fixed by the standard; the draws made from
// them are fixed by these functions' definitions, whatever the library.
TEST(RandomTest, UnitDrawsAreTheTop53BitsOfTheOutput) {
  std::mt19937_64 generator;
  std::mt19937_64 same;
  for (int i = 0; i < 1000; ++i) {
    const double unit = UniformUnit(generator);
    EXPECT_EQ(unit, static_cast<double>(same() >> 11) / 9007199254740992.0);
    EXPECT_GE(unit, 0.0);
    EXPECT_LT(unit, 1.0);
  }
}

// Lemire's method keeps the high half of output x count; the rejection only
// happens when the low half falls below 2^64 mod count.
TEST(RandomTest, IndexIsTheHighHalfOfOutputTimesCount) {
  std::mt19937_64 generator(20150526);
  std::mt19937_64 same(20150526);
  for (std::size_t count : {1u, 2u, 3u, 7u, 1000u, 123457u}) {
    for (int i = 0; i < 200; ++i) {
      const std::uint64_t x = same();
      const std::size_t index = UniformIndex(generator, count);
      // Without a rejection (almost surely, for these small counts) the
      // index is floor(x * count / 2^64); long double has a 64-bit mantissa.
      const auto expected =
          static_cast<std::size_t>(static_cast<long double>(x) * count / 18446744073709551616.0L);
      EXPECT_EQ(index, expected) << count;
      EXPECT_LT(index, count);
    }
  }
}

TEST(RandomTest, IndexIsUniformOverTheRange) {
  std::mt19937_64 generator(7);
  std::array<int, 6> counts{};
  for (int i = 0; i < 60000; ++i) ++counts[UniformIndex(generator, counts.size())];
  for (int count : counts) EXPECT_NEAR(count, 10000, 400);  // 4 standard deviations
}

TEST(RandomTest, RejectsOutputsThatWouldBiasTheFirstIndices) {
  // count = 2^63 + 1: 2^64 mod count = 2^63 - 1, so about half the outputs
  // are drawn again; every index still lies in range.
  const std::size_t count = (std::size_t{1} << 63) + 1;
  std::mt19937_64 generator(3);
  for (int i = 0; i < 100; ++i) EXPECT_LT(UniformIndex(generator, count), count);
  EXPECT_THROW(UniformIndex(generator, 0), std::invalid_argument);
}

TEST(RandomTest, MatchesTheStandardLibraryOfThisBuild) {
  // Not a property of the standard: libstdc++ 11+ uses the same method, so
  // on this project's toolchain std::uniform_int_distribution agrees (the
  // reason switching the RANSAC sampler kept its samples).
#if defined(__GLIBCXX__) && defined(__SIZEOF_INT128__)
  std::mt19937_64 ours(42), theirs(42);
  for (std::size_t count : {3u, 17u, 4096u, 99991u}) {
    std::uniform_int_distribution<std::size_t> pick(0, count - 1);
    for (int i = 0; i < 500; ++i) EXPECT_EQ(UniformIndex(ours, count), pick(theirs));
  }
#endif
}

}  // namespace
}  // namespace roboflow::core
