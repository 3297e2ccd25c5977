#pragma once
/// \file random.h
/// A small, portable random generator: SplitMix64 (Steele, Lea & Flood 2014) with Box-Muller
/// normals. The standard library's distributions differ between implementations; these give
/// the same numbers everywhere, which furrow's byte-identical results need.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace furrow {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1).
  double uniform_open() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
  /// Standard normal (Box-Muller).
  double normal() {
    const double u1 = uniform_open(), u2 = uniform_open();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  /// N(0, sd^2) clipped at 3 sd.
  double clipped_normal(double sd) { return sd * std::clamp(normal(), -3.0, 3.0); }

 private:
  std::uint64_t state_;
};

}  // namespace furrow
