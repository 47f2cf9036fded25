#include "roboflow/perception/matching.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace roboflow::perception {
namespace {

// Totals closer than this are ties (floating-point sums of the same
// dissimilarities in another order differ by a few ulps).
constexpr double kTieTolerance = 1e-12;

std::string FormatDims(const std::array<double, 3>& d) {
  return fmt::format("[{:.3f}, {:.3f}, {:.3f}]", d[0], d[1], d[2]);
}

// Exact search over assignments of object landmarks (rows) to objects
// (columns): depth-first, landmarks in order, objects by ascending index,
// "unmatched" tried last, so the first optimum found is the lexicographically
// smallest one and later ties never replace it.
class AssignmentSearch {
 public:
  // feasible[i]: (object, dissimilarity) pairs within the threshold, by object index.
  explicit AssignmentSearch(std::vector<std::vector<std::pair<int, double>>> feasible, int object_count)
      : feasible_(std::move(feasible)), used_(static_cast<std::size_t>(object_count), 0) {
    const std::size_t n = feasible_.size();
    // Suffix bounds: landmarks from i on with no candidate at all will stay
    // unmatched; the others cost at least their cheapest candidate.
    hopeless_after_.assign(n + 1, 0);
    cheapest_after_.assign(n + 1, 0.0);
    for (std::size_t i = n; i-- > 0;) {
      hopeless_after_[i] = hopeless_after_[i + 1] + (feasible_[i].empty() ? 1 : 0);
      double cheapest = 0.0;
      if (!feasible_[i].empty()) {
        cheapest = std::numeric_limits<double>::infinity();
        for (const auto& [object, cost] : feasible_[i]) cheapest = std::min(cheapest, cost);
      }
      cheapest_after_[i] = cheapest_after_[i + 1] + cheapest;
    }
    current_.assign(n, -1);
    best_.assign(n, -1);
  }

  const std::vector<int>& Solve() {
    Visit(0, 0, 0.0);
    return best_;
  }

 private:
  void Visit(std::size_t i, int unmatched, double cost) {
    const int unmatched_bound = unmatched + hopeless_after_[i];
    if (unmatched_bound > best_unmatched_) return;
    // With as few unmatched as the best, every other remaining landmark must
    // match, so the cost can only grow by at least the cheapest candidates.
    if (unmatched_bound == best_unmatched_ && cost + cheapest_after_[i] >= best_cost_ - kTieTolerance) return;
    if (i == feasible_.size()) {
      best_unmatched_ = unmatched;
      best_cost_ = cost;
      best_ = current_;
      return;
    }
    for (const auto& [object, dissimilarity] : feasible_[i]) {
      if (used_[static_cast<std::size_t>(object)]) continue;
      used_[static_cast<std::size_t>(object)] = 1;
      current_[i] = object;
      Visit(i + 1, unmatched, cost + dissimilarity);
      used_[static_cast<std::size_t>(object)] = 0;
    }
    current_[i] = -1;
    Visit(i + 1, unmatched + 1, cost);
  }

  std::vector<std::vector<std::pair<int, double>>> feasible_;
  std::vector<std::uint8_t> used_;
  std::vector<int> hopeless_after_;
  std::vector<double> cheapest_after_;
  std::vector<int> current_;
  std::vector<int> best_;
  int best_unmatched_ = std::numeric_limits<int>::max();
  double best_cost_ = std::numeric_limits<double>::infinity();
};

bool ValidDims(const std::array<double, 3>& dims) {
  return std::all_of(dims.begin(), dims.end(), [](double d) { return std::isfinite(d) && d >= 0; });
}

}  // namespace

const char* ToString(MatchStatus status) {
  switch (status) {
    case MatchStatus::kMatched:
      return "matched";
    case MatchStatus::kNotFound:
      return "not_found";
    case MatchStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

std::array<double, 3> SortedDims(const std::array<double, 3>& dims) {
  return {std::min(dims[0], dims[1]), std::max(dims[0], dims[1]), dims[2]};
}

double Dissimilarity(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  const std::array<double, 3> sa = SortedDims(a), sb = SortedDims(b);
  return std::sqrt((sa[0] - sb[0]) * (sa[0] - sb[0]) + (sa[1] - sb[1]) * (sa[1] - sb[1]) +
                   (sa[2] - sb[2]) * (sa[2] - sb[2]));
}

LandmarkAssignment MatchLandmarks(const std::vector<Landmark>& landmarks,
                                  const std::vector<PerceivedObject>& objects,
                                  const std::vector<PerceivedMarker>& markers, const MatchOptions& options) {
  LandmarkAssignment result;
  auto invalid = [&](std::string error) {
    LandmarkAssignment bad;
    bad.status = MatchStatus::kInvalidInput;
    bad.error = std::move(error);
    return bad;
  };
  if (!std::isfinite(options.threshold) || options.threshold < 0) {
    return invalid(
        fmt::format("similarity threshold must be a finite number >= 0, got {}", options.threshold));
  }
  std::vector<std::size_t> object_landmarks;
  for (std::size_t l = 0; l < landmarks.size(); ++l) {
    if (const auto* dims = std::get_if<ObjectDims>(&landmarks[l].kind)) {
      if (!ValidDims(dims->dims)) {
        return invalid(fmt::format("landmark \"{}\": dims must be finite and >= 0, got [{}, {}, {}]",
                                   landmarks[l].name, dims->dims[0], dims->dims[1], dims->dims[2]));
      }
      object_landmarks.push_back(l);
    }
  }
  if (static_cast<int>(object_landmarks.size()) > kMaxObjectLandmarks) {
    return invalid(fmt::format("{} object landmarks; at most {} can be matched", object_landmarks.size(),
                               kMaxObjectLandmarks));
  }

  // Candidate objects and, per object landmark, the feasible ones.
  std::vector<int> candidates;
  int incomplete = 0;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    if (objects[o].complete() || options.match_incomplete_objects) {
      candidates.push_back(static_cast<int>(o));
    } else {
      ++incomplete;
    }
  }
  std::vector<std::vector<std::pair<int, double>>> feasible(object_landmarks.size());
  for (std::size_t i = 0; i < object_landmarks.size(); ++i) {
    const auto& dims = std::get<ObjectDims>(landmarks[object_landmarks[i]].kind).dims;
    for (int o : candidates) {
      const double d = Dissimilarity(dims, objects[static_cast<std::size_t>(o)].dims);
      if (d <= options.threshold) feasible[i].emplace_back(o, d);
    }
  }
  const std::vector<int> assigned = AssignmentSearch(feasible, static_cast<int>(objects.size())).Solve();

  result.matches.resize(landmarks.size());
  std::vector<int> landmark_of_object(objects.size(), -1);
  for (std::size_t i = 0; i < object_landmarks.size(); ++i) {
    if (assigned[i] >= 0)
      landmark_of_object[static_cast<std::size_t>(assigned[i])] = static_cast<int>(object_landmarks[i]);
  }
  for (std::size_t i = 0; i < object_landmarks.size(); ++i) {
    const std::size_t l = object_landmarks[i];
    LandmarkMatch& match = result.matches[l];
    match.landmark = landmarks[l].name;
    const auto& dims = std::get<ObjectDims>(landmarks[l].kind).dims;
    if (assigned[i] >= 0) {
      match.index = assigned[i];
      match.dissimilarity = Dissimilarity(dims, objects[static_cast<std::size_t>(assigned[i])].dims);
      result.total_dissimilarity += match.dissimilarity;
      continue;
    }
    if (!feasible[i].empty()) {
      std::string taken;
      for (const auto& [object, d] : feasible[i]) {
        const int other = landmark_of_object[static_cast<std::size_t>(object)];
        taken += fmt::format("{}object {} ({:.3f} m) is \"{}\"", taken.empty() ? "" : ", ", object, d,
                             other >= 0 ? landmarks[static_cast<std::size_t>(other)].name : "?");
      }
      match.reason =
          fmt::format("every perceived object within {} m of dims {} is matched to another landmark: {}",
                      options.threshold, FormatDims(SortedDims(dims)), taken);
      continue;
    }
    // The nearest object in dims, to say how far off it was.
    int closest = -1;
    double closest_d = std::numeric_limits<double>::infinity();
    for (int o : candidates) {
      const double d = Dissimilarity(dims, objects[static_cast<std::size_t>(o)].dims);
      if (d < closest_d) {
        closest_d = d;
        closest = o;
      }
    }
    const std::string skipped =
        incomplete > 0 ? fmt::format("; {} cut by the image border or occluded not considered", incomplete)
                       : "";
    if (closest < 0) {
      match.reason =
          fmt::format("no perceived object to match dims {}{}", FormatDims(SortedDims(dims)), skipped);
    } else {
      match.reason = fmt::format(
          "no perceived object within {} m of dims {}: the closest, object {} {}, is {:.3f} m off{}",
          options.threshold, FormatDims(SortedDims(dims)), closest,
          FormatDims(objects[static_cast<std::size_t>(closest)].dims), closest_d, skipped);
    }
  }

  // Markers: by id; when the same id is seen twice, the first in perception
  // order (nearest).
  for (std::size_t l = 0; l < landmarks.size(); ++l) {
    const auto* marker = std::get_if<MarkerId>(&landmarks[l].kind);
    if (marker == nullptr) continue;
    LandmarkMatch& match = result.matches[l];
    match.landmark = landmarks[l].name;
    match.is_marker = true;
    for (std::size_t m = 0; m < markers.size(); ++m) {
      if (markers[m].id == marker->id) {
        match.index = static_cast<int>(m);
        break;
      }
    }
    if (match.index < 0) match.reason = fmt::format("no marker with id {} perceived", marker->id);
  }

  const bool all = std::all_of(result.matches.begin(), result.matches.end(),
                               [](const LandmarkMatch& m) { return m.matched(); });
  result.status = all ? MatchStatus::kMatched : MatchStatus::kNotFound;
  return result;
}

}  // namespace roboflow::perception
