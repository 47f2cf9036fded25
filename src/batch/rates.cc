// Wilson score intervals for the report's and compare's success rates.

#include "roboflow/batch/rates.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace roboflow::batch {

RateInterval WilsonInterval(int successes, int trials) {
  RateInterval rate;
  rate.successes = successes;
  rate.trials = trials;
  if (trials <= 0) return rate;
  constexpr double kZ = 1.959963984540054;  // the 97.5 % quantile of the standard normal
  const double n = trials;
  const double p = static_cast<double>(successes) / n;
  const double z2 = kZ * kZ;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = kZ * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  rate.low = std::clamp(centre - half, 0.0, 1.0);
  rate.high = std::clamp(centre + half, 0.0, 1.0);
  // At 0/n and n/n the exact end is 0 or 1; rounding must not move it.
  if (successes == 0) rate.low = 0.0;
  if (successes == trials) rate.high = 1.0;
  return rate;
}

std::string RateText(const RateInterval& rate) {
  if (rate.trials == 0) return "\u2013";
  return fmt::format("{}/{} ({:.0f} %, 95 % CI {:.0f}\u2013{:.0f} %)", rate.successes, rate.trials,
                     100.0 * rate.rate(), 100.0 * rate.low, 100.0 * rate.high);
}

int CompareRates(const RateInterval& baseline, const RateInterval& current) {
  if (baseline.trials == 0 || current.trials == 0) return 0;
  if (current.high < baseline.low) return -1;
  if (current.low > baseline.high) return 1;
  return 0;
}

}  // namespace roboflow::batch
