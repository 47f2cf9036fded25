#include "roboflow/core/random.h"

#include <cstdint>
#include <stdexcept>

namespace roboflow::core {
namespace {

// The 128-bit product of two 64-bit numbers as (high, low) halves, in
// portable arithmetic (no compiler's 128-bit integer type).
struct Product128 {
  std::uint64_t high = 0;
  std::uint64_t low = 0;
};

Product128 Multiply(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a_low = a & 0xffffffffULL, a_high = a >> 32;
  const std::uint64_t b_low = b & 0xffffffffULL, b_high = b >> 32;
  const std::uint64_t low_low = a_low * b_low;
  const std::uint64_t high_low = a_high * b_low;
  const std::uint64_t low_high = a_low * b_high;
  const std::uint64_t high_high = a_high * b_high;
  const std::uint64_t middle = (low_low >> 32) + (high_low & 0xffffffffULL) + (low_high & 0xffffffffULL);
  return {high_high + (high_low >> 32) + (low_high >> 32) + (middle >> 32),
          (middle << 32) | (low_low & 0xffffffffULL)};
}

}  // namespace

double UniformUnit(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

std::size_t UniformIndex(std::mt19937_64& generator, std::size_t count) {
  if (count == 0) throw std::invalid_argument("UniformIndex: no index to draw from an empty range");
  const std::uint64_t range = count;
  Product128 product = Multiply(generator(), range);
  if (product.low < range) {
    // Outputs whose low half falls below 2^64 mod range would make the
    // first few values one draw more likely: draw again.
    const std::uint64_t threshold = (0 - range) % range;
    while (product.low < threshold) product = Multiply(generator(), range);
  }
  return static_cast<std::size_t>(product.high);
}

std::uint64_t StreamSeed(std::uint64_t seed, std::string_view name) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a: fixed on every platform (std::hash is not)
  for (const char c : name) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  std::uint64_t x = (seed ^ hash) + 0x9e3779b97f4a7c15ULL;  // SplitMix64 finaliser
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace roboflow::core
