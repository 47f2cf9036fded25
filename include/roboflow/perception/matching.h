#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "roboflow/perception/markers.h"
#include "roboflow/perception/objects.h"

// Landmark matching, actions.md §3 step 1: an action's object landmarks are
// assigned one-to-one to perceived objects minimising the total
// dissimilarity (Euclidean norm of the difference of sorted dims), every
// match within the threshold; marker landmarks match the marker with their id.
namespace roboflow::perception {

struct ObjectDims {
  std::array<double, 3> dims{};  // any order; sorted before comparing
};
struct MarkerId {
  int id = 0;
};

struct Landmark {
  std::string name;
  std::variant<ObjectDims, MarkerId> kind;
};

struct MatchOptions {
  double threshold = 0.075;  // m, the action's (or node's) `similarity`
  // Objects cut by the image border or partly occluded have boxes smaller
  // than the object; by default they are not matched (docs/perception.md).
  bool match_incomplete_objects = false;
};

// One landmark's outcome.
struct LandmarkMatch {
  std::string landmark;
  bool is_marker = false;
  int index = -1;              // into the perceived objects / markers; -1: unmatched
  double dissimilarity = 0.0;  // m (0 for markers); meaningful when matched
  std::string reason;          // why it is unmatched
  bool matched() const { return index >= 0; }
};

enum class MatchStatus {
  kMatched,       // every landmark matched
  kNotFound,      // at least one landmark unmatched (actions.md: not_found)
  kInvalidInput,  // bad threshold or dims; `error` says which
};

const char* ToString(MatchStatus status);

struct LandmarkAssignment {
  MatchStatus status = MatchStatus::kMatched;
  std::vector<LandmarkMatch> matches;  // one per landmark, in the landmarks' order
  double total_dissimilarity = 0.0;    // over the matched object landmarks
  std::string error;                   // kInvalidInput only
};

// [min(x, y), max(x, y), z], actions.md §2.
std::array<double, 3> SortedDims(const std::array<double, 3>& dims);
// Euclidean norm of the difference of the sorted dims.
double Dissimilarity(const std::array<double, 3>& a, const std::array<double, 3>& b);

// The assignment, by exact search over assignments (docs/perception.md):
// first the most landmarks matched, then the least total dissimilarity; ties
// (totals within 1e-12 m) go to the assignment that is first in
// lexicographic order of object indices, landmarks taken in the given order.
// At most kMaxObjectLandmarks object landmarks.
inline constexpr int kMaxObjectLandmarks = 16;
LandmarkAssignment MatchLandmarks(const std::vector<Landmark>& landmarks,
                                  const std::vector<PerceivedObject>& objects,
                                  const std::vector<PerceivedMarker>& markers,
                                  const MatchOptions& options = {});

}  // namespace roboflow::perception
