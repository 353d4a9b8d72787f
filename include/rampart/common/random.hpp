/** @file
 * A seeded random number generator whose streams are identical on every platform and standard
 * library.
 *
 * std::normal_distribution and friends are implementation-defined, so a simulation that used them
 * would not replay bit for bit elsewhere. Rng draws from std::mt19937_64 (whose output the standard
 * fixes) and implements its own distributions.
 */
#pragma once

#include <cstdint>
#include <random>

namespace rampart {

class Rng {
 public:
  /** @param seed any value; the same seed gives the same stream everywhere. */
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  Rng(const Rng&) = default;
  Rng& operator=(const Rng&) = default;

  /** Uniform in [0, 1), 53 random bits. */
  double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /** Uniform in [lo, hi). */
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /** Uniform integer in [lo, hi] (inclusive), without modulo bias. @pre lo <= hi. */
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  /** Normal with the given mean and standard deviation (Marsaglia's polar method). */
  double Normal(double mean = 0.0, double stddev = 1.0);
  /** True with probability @p p. */
  bool Bernoulli(double p) { return Uniform01() < p; }

  /** An independent generator for a named sub-stream, so that adding draws to one component does
   * not shift the random numbers of another. */
  Rng Fork(std::uint64_t stream_id);

  std::uint64_t NextU64() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace rampart
