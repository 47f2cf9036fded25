#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string_view>

// Draws from a std::mt19937_64 that are the same with every standard library.
// The standard fixes the generator's output sequence but not the algorithms
// of its distributions (std::uniform_real_distribution and
// std::uniform_int_distribution differ between libstdc++, libc++ and MSVC),
// so every random draw of the product goes through these.
namespace roboflow::core {

// Uniform in [0, 1): the top 53 bits of one output.
double UniformUnit(std::mt19937_64& generator);

// Uniform in [0, count), count > 0, unbiased: Lemire's multiply-and-shift
// with rejection ("Fast Random Integer Generation in an Interval", 2019).
// Consumes one output, rarely more. It is also what libstdc++ (GCC 11 and
// later) does for std::uniform_int_distribution over a 64-bit generator, so
// switching to it kept the draws this project made on Debian's GCC 12.
std::size_t UniformIndex(std::mt19937_64& generator, std::size_t count);

// The seed of a named stream of draws: SplitMix64's finaliser of
// `seed ^ FNV-1a(name)`. Nearby seeds (0, 1, 2, ...) land far apart, and each
// name (a randomized object, the sensor model) draws from a stream of its own,
// so one stream's draws never shift another's. Part of what a seed means:
// changing it changes every recorded layout and noisy frame.
std::uint64_t StreamSeed(std::uint64_t seed, std::string_view name);

}  // namespace roboflow::core
