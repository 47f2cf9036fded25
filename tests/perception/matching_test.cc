#include "roboflow/perception/matching.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace roboflow::perception {
namespace {

using ::testing::HasSubstr;

PerceivedObject Object(double a, double b, double c, bool complete = true) {
  PerceivedObject object;
  object.dims = SortedDims({a, b, c});
  object.cut_by_border = !complete;
  return object;
}

PerceivedMarker Marker(int id, double distance) {
  PerceivedMarker marker;
  marker.id = id;
  marker.distance = distance;
  return marker;
}

Landmark Dims(const std::string& name, double a, double b, double c) { return {name, ObjectDims{{a, b, c}}}; }
Landmark MarkerLandmark(const std::string& name, int id) { return {name, MarkerId{id}}; }

TEST(DissimilarityTest, SortsTheHorizontalSidesBeforeTheEuclideanNorm) {
  EXPECT_EQ(SortedDims({0.3, 0.2, 0.1}), (std::array<double, 3>{0.2, 0.3, 0.1}));
  EXPECT_EQ(SortedDims({0.2, 0.3, 0.4}), (std::array<double, 3>{0.2, 0.3, 0.4}));
  EXPECT_DOUBLE_EQ(Dissimilarity({0.05, 0.08, 0.05}, {0.08, 0.05, 0.05}), 0.0);
  EXPECT_DOUBLE_EQ(Dissimilarity({0.0, 0.3, 0.0}, {0.0, 0.0, 0.4}), 0.5);  // [0, .3, 0] vs [0, 0, .4]
  EXPECT_DOUBLE_EQ(Dissimilarity({0.1, 0.1, 0.1}, {0.1, 0.1, 0.2}), 0.1);
}

TEST(MatchLandmarksTest, PicksTheObjectClosestInDims) {
  const std::vector<PerceivedObject> objects = {Object(0.22, 0.30, 0.12), Object(0.05, 0.05, 0.05),
                                                Object(0.04, 0.04, 0.04)};
  const auto result = MatchLandmarks({Dims("block", 0.05, 0.05, 0.05)}, objects, {});
  ASSERT_EQ(result.status, MatchStatus::kMatched);
  ASSERT_EQ(result.matches.size(), 1u);
  EXPECT_EQ(result.matches[0].landmark, "block");
  EXPECT_EQ(result.matches[0].index, 1);
  EXPECT_DOUBLE_EQ(result.matches[0].dissimilarity, 0.0);
  EXPECT_FALSE(result.matches[0].is_marker);
}

TEST(MatchLandmarksTest, MinimisesTheTotalNotEachLandmarkGreedily) {
  // Heights only: objects 0.10 and 0.14, landmarks a = 0.11 and b = 0.06.
  // Greedy in landmark order gives a -> 0 (0.01) and b -> 1 (0.08), total
  // 0.09; the optimum is a -> 1 (0.03) and b -> 0 (0.04), total 0.07.
  const std::vector<PerceivedObject> objects = {Object(0.10, 0.10, 0.10), Object(0.10, 0.10, 0.14)};
  const auto result = MatchLandmarks({Dims("a", 0.10, 0.10, 0.11), Dims("b", 0.10, 0.10, 0.06)}, objects, {},
                                     {.threshold = 0.1});
  ASSERT_EQ(result.status, MatchStatus::kMatched);
  EXPECT_EQ(result.matches[0].index, 1);
  EXPECT_EQ(result.matches[1].index, 0);
  EXPECT_NEAR(result.matches[0].dissimilarity, 0.03, 1e-12);
  EXPECT_NEAR(result.matches[1].dissimilarity, 0.04, 1e-12);
  EXPECT_NEAR(result.total_dissimilarity, 0.07, 1e-12);
}

TEST(MatchLandmarksTest, OneToOneGivesTheOnlyFeasibleObjectToTheLandmarkThatNeedsIt) {
  // a fits both objects, b fits only object 0: a must take object 1.
  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05), Object(0.05, 0.05, 0.09)};
  const auto result = MatchLandmarks({Dims("a", 0.05, 0.05, 0.06), Dims("b", 0.05, 0.05, 0.04)}, objects, {},
                                     {.threshold = 0.035});
  ASSERT_EQ(result.status, MatchStatus::kMatched);
  EXPECT_EQ(result.matches[0].index, 1);
  EXPECT_EQ(result.matches[1].index, 0);
}

TEST(MatchLandmarksTest, TiesGoToTheLowestObjectIndicesInLandmarkOrder) {
  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05), Object(0.05, 0.05, 0.05),
                                                Object(0.05, 0.05, 0.05)};
  const auto one = MatchLandmarks({Dims("a", 0.05, 0.05, 0.05)}, objects, {});
  ASSERT_EQ(one.status, MatchStatus::kMatched);
  EXPECT_EQ(one.matches[0].index, 0);
  const auto two = MatchLandmarks({Dims("a", 0.05, 0.05, 0.05), Dims("b", 0.05, 0.05, 0.05)}, objects, {});
  ASSERT_EQ(two.status, MatchStatus::kMatched);
  EXPECT_EQ(two.matches[0].index, 0);
  EXPECT_EQ(two.matches[1].index, 1);
  // Equal totals from different dissimilarities: a -> 0 + b -> 1 costs
  // 0.03 + 0.05, a -> 1 + b -> 0 costs 0.04 + 0.04. The first in
  // lexicographic order (first landmark -> lowest index) wins.
  const std::vector<PerceivedObject> pair = {Object(0.10, 0.10, 0.13), Object(0.10, 0.10, 0.14)};
  const auto tie = MatchLandmarks({Dims("a", 0.10, 0.10, 0.10), Dims("b", 0.10, 0.10, 0.09)}, pair, {});
  ASSERT_EQ(tie.status, MatchStatus::kMatched);
  EXPECT_EQ(tie.matches[0].index, 0);
  EXPECT_EQ(tie.matches[1].index, 1);
  EXPECT_NEAR(tie.total_dissimilarity, 0.08, 1e-12);
  // The landmarks' order decides: with b first, b takes object 0.
  const auto swapped = MatchLandmarks({Dims("b", 0.10, 0.10, 0.09), Dims("a", 0.10, 0.10, 0.10)}, pair, {});
  ASSERT_EQ(swapped.status, MatchStatus::kMatched);
  EXPECT_EQ(swapped.matches[0].index, 0);
  EXPECT_EQ(swapped.matches[1].index, 1);
  EXPECT_NEAR(swapped.matches[0].dissimilarity, 0.04, 1e-12);
}

TEST(MatchLandmarksTest, ThresholdIsInclusiveAndSizesJustOutsideAreNotFound) {
  // 0.25 and 0.5 are exact in binary: the dissimilarity is exactly 0.25.
  const std::vector<PerceivedObject> exact = {Object(0.5, 0.5, 0.5)};
  EXPECT_EQ(MatchLandmarks({Dims("a", 0.5, 0.5, 0.25)}, exact, {}, {.threshold = 0.25}).status,
            MatchStatus::kMatched);

  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05)};
  const auto inside = MatchLandmarks({Dims("block", 0.05, 0.05, 0.05 + 0.075 - 1e-6)}, objects, {});
  ASSERT_EQ(inside.status, MatchStatus::kMatched);
  EXPECT_NEAR(inside.matches[0].dissimilarity, 0.075 - 1e-6, 1e-12);

  const auto outside = MatchLandmarks({Dims("block", 0.05, 0.05, 0.05 + 0.075 + 1e-6)}, objects, {});
  ASSERT_EQ(outside.status, MatchStatus::kNotFound);
  EXPECT_FALSE(outside.matches[0].matched());
  EXPECT_EQ(outside.matches[0].reason,
            "no perceived object within 0.075 m of dims [0.050, 0.050, 0.125]: the closest, object 0 "
            "[0.050, 0.050, 0.050], is 0.075 m off");
  // A wider threshold (the node's similarity) accepts it.
  EXPECT_EQ(MatchLandmarks({Dims("block", 0.05, 0.05, 0.05 + 0.075 + 1e-6)}, objects, {}, {.threshold = 0.15})
                .status,
            MatchStatus::kMatched);
}

TEST(MatchLandmarksTest, WhenTwoLandmarksCompeteForOneObjectTheCheaperWinsAndTheOtherSaysWhy) {
  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05), Object(0.3, 0.3, 0.3)};
  const auto result =
      MatchLandmarks({Dims("far", 0.05, 0.05, 0.08), Dims("near", 0.05, 0.05, 0.06)}, objects, {});
  ASSERT_EQ(result.status, MatchStatus::kNotFound);
  EXPECT_FALSE(result.matches[0].matched());
  EXPECT_EQ(result.matches[1].index, 0);
  EXPECT_EQ(
      result.matches[0].reason,
      "every perceived object within 0.075 m of dims [0.050, 0.050, 0.080] is matched to another landmark: "
      "object 0 (0.030 m) is \"near\"");
}

TEST(MatchLandmarksTest, IncompleteObjectsAreSkippedUnlessAsked) {
  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05, /*complete=*/false)};
  const auto skipped = MatchLandmarks({Dims("block", 0.05, 0.05, 0.05)}, objects, {});
  ASSERT_EQ(skipped.status, MatchStatus::kNotFound);
  EXPECT_EQ(
      skipped.matches[0].reason,
      "no perceived object to match dims [0.050, 0.050, 0.050]; 1 cut by the image border or occluded not "
      "considered");
  const auto used =
      MatchLandmarks({Dims("block", 0.05, 0.05, 0.05)}, objects, {}, {.match_incomplete_objects = true});
  EXPECT_EQ(used.status, MatchStatus::kMatched);
}

TEST(MatchLandmarksTest, MarkersMatchByIdTheNearestWhenSeenTwice) {
  const std::vector<PerceivedMarker> markers = {Marker(3, 1.0), Marker(7, 0.8), Marker(7, 1.2)};
  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05)};
  const auto result = MatchLandmarks(
      {MarkerLandmark("handle", 7), Dims("block", 0.05, 0.05, 0.05), MarkerLandmark("door", 3)}, objects,
      markers);
  ASSERT_EQ(result.status, MatchStatus::kMatched);
  ASSERT_EQ(result.matches.size(), 3u);
  EXPECT_TRUE(result.matches[0].is_marker);
  EXPECT_EQ(result.matches[0].landmark, "handle");
  EXPECT_EQ(result.matches[0].index, 1);
  EXPECT_EQ(result.matches[1].index, 0);
  EXPECT_EQ(result.matches[2].index, 0);

  const auto missing = MatchLandmarks({MarkerLandmark("handle", 9)}, objects, markers);
  ASSERT_EQ(missing.status, MatchStatus::kNotFound);
  EXPECT_EQ(missing.matches[0].reason, "no marker with id 9 perceived");
}

TEST(MatchLandmarksTest, NothingPerceivedIsNotFoundForEveryLandmark) {
  const auto result = MatchLandmarks({Dims("a", 0.05, 0.05, 0.05), MarkerLandmark("m", 1)}, {}, {});
  ASSERT_EQ(result.status, MatchStatus::kNotFound);
  EXPECT_EQ(result.matches[0].reason, "no perceived object to match dims [0.050, 0.050, 0.050]");
  EXPECT_EQ(result.matches[1].reason, "no marker with id 1 perceived");
  EXPECT_STREQ(ToString(result.status), "not_found");
  // No landmarks: trivially matched.
  EXPECT_EQ(MatchLandmarks({}, {}, {}).status, MatchStatus::kMatched);
}

TEST(MatchLandmarksTest, BadThresholdsAndDimsAreInvalidInputWithTheReason) {
  const std::vector<PerceivedObject> objects = {Object(0.05, 0.05, 0.05)};
  const auto negative = MatchLandmarks({Dims("a", 0.05, 0.05, 0.05)}, objects, {}, {.threshold = -0.1});
  EXPECT_EQ(negative.status, MatchStatus::kInvalidInput);
  EXPECT_EQ(negative.error, "similarity threshold must be a finite number >= 0, got -0.1");
  const auto nan = MatchLandmarks({Dims("a", std::nan(""), 0.05, 0.05)}, objects, {});
  EXPECT_EQ(nan.status, MatchStatus::kInvalidInput);
  EXPECT_THAT(nan.error, HasSubstr("landmark \"a\": dims must be finite and >= 0, got [nan, 0.05, 0.05]"));
  std::vector<Landmark> many;
  for (int i = 0; i <= kMaxObjectLandmarks; ++i)
    many.push_back(Dims("l" + std::to_string(i), 0.05, 0.05, 0.05));
  const auto too_many = MatchLandmarks(many, objects, {});
  EXPECT_EQ(too_many.status, MatchStatus::kInvalidInput);
  EXPECT_EQ(too_many.error, "17 object landmarks; at most 16 can be matched");
}

// The search against brute force over every injective assignment (plus
// "unmatched") on seeded random instances: same number matched, same total.
TEST(MatchLandmarksTest, AgreesWithBruteForceOnRandomInstances) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> size(0.03, 0.15);
  for (int trial = 0; trial < 300; ++trial) {
    const int n_landmarks = 1 + static_cast<int>(rng() % 4);
    const int n_objects = static_cast<int>(rng() % 6);
    std::vector<Landmark> landmarks;
    for (int i = 0; i < n_landmarks; ++i)
      landmarks.push_back(Dims("l" + std::to_string(i), size(rng), size(rng), size(rng)));
    std::vector<PerceivedObject> objects;
    for (int j = 0; j < n_objects; ++j) objects.push_back(Object(size(rng), size(rng), size(rng)));
    const double threshold = 0.06;
    const auto result = MatchLandmarks(landmarks, objects, {}, {.threshold = threshold});
    ASSERT_NE(result.status, MatchStatus::kInvalidInput);

    // Brute force: each landmark picks an object or -1, no object twice.
    int best_matched = -1;
    double best_total = std::numeric_limits<double>::infinity();
    std::vector<int> choice(static_cast<std::size_t>(n_landmarks), -1);
    const auto& dims_of = [&](int i) {
      return std::get<ObjectDims>(landmarks[static_cast<std::size_t>(i)].kind).dims;
    };
    std::function<void(int)> visit = [&](int i) {
      if (i == n_landmarks) {
        int matched = 0;
        double total = 0;
        for (int k = 0; k < n_landmarks; ++k) {
          const int o = choice[static_cast<std::size_t>(k)];
          if (o < 0) continue;
          for (int m = 0; m < k; ++m) {
            if (choice[static_cast<std::size_t>(m)] == o) return;
          }
          const double d = Dissimilarity(dims_of(k), objects[static_cast<std::size_t>(o)].dims);
          if (d > threshold) return;
          ++matched;
          total += d;
        }
        if (matched > best_matched || (matched == best_matched && total < best_total)) {
          best_matched = matched;
          best_total = total;
        }
        return;
      }
      for (int o = -1; o < n_objects; ++o) {
        choice[static_cast<std::size_t>(i)] = o;
        visit(i + 1);
      }
    };
    visit(0);
    const int matched = static_cast<int>(std::count_if(result.matches.begin(), result.matches.end(),
                                                       [](const LandmarkMatch& m) { return m.matched(); }));
    EXPECT_EQ(matched, best_matched) << "trial " << trial;
    EXPECT_NEAR(result.total_dissimilarity, best_total, 1e-9) << "trial " << trial;
    EXPECT_EQ(result.status, matched == n_landmarks ? MatchStatus::kMatched : MatchStatus::kNotFound);
  }
}

}  // namespace
}  // namespace roboflow::perception
