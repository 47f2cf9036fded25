// The workers' peak memory over a batch's records, as the summary line
// (stderr at the end of `roboflow batch`) gives it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "roboflow/batch/batch.h"

namespace roboflow::batch {
namespace {

TEST(PeakMemoryTest, MedianLargestAndWhose) {
  const std::optional<PeakMemory> odd = PeakMemoryOf({{"a", 150.0}, {"b", 212.5}, {"c", 140.0}});
  ASSERT_TRUE(odd.has_value());
  EXPECT_EQ(odd->jobs, 3);
  EXPECT_EQ(odd->median_mb, 150.0);
  EXPECT_EQ(odd->max_mb, 212.5);
  EXPECT_EQ(odd->max_job, "b");
  const std::optional<PeakMemory> even =
      PeakMemoryOf({{"a", 100.0}, {"b", 300.0}, {"c", 300.0}, {"d", 120.0}});
  ASSERT_TRUE(even.has_value());
  EXPECT_EQ(even->median_mb, 210.0);
  EXPECT_EQ(even->max_job, "b");  // the first of a tie
  EXPECT_FALSE(PeakMemoryOf({}).has_value());
}

TEST(PeakMemoryTest, TheSummaryLineEndsWithIt) {
  BatchSummary summary;
  summary.suite = "s";
  summary.total = 2;
  summary.ok = 2;
  summary.ran = 2;
  EXPECT_EQ(SummaryLine(summary, "out"),
            "batch s: 2 jobs, 2 ok, 0 failed (2 run now, 0 done before, 0 recovered); results in out");
  summary.memory = PeakMemoryOf({{"0123456789ab", 148.54}, {"ba9876543210", 238.9}});
  EXPECT_EQ(
      SummaryLine(summary, "out"),
      "batch s: 2 jobs, 2 ok, 0 failed (2 run now, 0 done before, 0 recovered); results in out; workers' "
      "peak memory (max_rss_mb) median 193.7 MB, largest 238.9 MB (job ba9876543210)");
}

}  // namespace
}  // namespace roboflow::batch
