#pragma once

#include <string>

// Success rates as k of n with a Wilson score interval, for the report and
// for compare's rate-level verdict.
namespace roboflow::batch {

struct RateInterval {
  int successes = 0;
  int trials = 0;
  double low = 0.0;   // lower end of the 95 % Wilson interval, in [0, 1]
  double high = 1.0;  // upper end; [0, 1] when there are no trials
  double rate() const { return trials == 0 ? 0.0 : static_cast<double>(successes) / trials; }
};

// The Wilson score interval at 95 % (z = 1.959964): unlike the normal
// approximation it stays inside [0, 1] and is not zero-width at 0/n or n/n,
// which is what small suites (a few seeds per scenario) give.
RateInterval WilsonInterval(int successes, int trials);

// "3/4 (75 %, 95 % CI 30–95 %)"; "–" when there are no trials. Plain text
// except for the en dashes (UTF-8).
std::string RateText(const RateInterval& rate);

// Two rates differ beyond chance when their intervals do not overlap;
// -1: `current` lies wholly below `baseline`, +1: wholly above, 0: overlap
// (or either has no trials).
int CompareRates(const RateInterval& baseline, const RateInterval& current);

}  // namespace roboflow::batch
