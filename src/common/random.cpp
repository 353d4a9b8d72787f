#include "rampart/common/random.hpp"

#include <cmath>

#include "rampart/common/error.hpp"

namespace rampart {

std::int64_t Rng::UniformInt(std::int64_t lo, std::int64_t hi) {
  RAMPART_DEMAND(lo <= hi, "UniformInt({}, {})", lo, hi);
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(engine_());  // the full 64-bit range
  // rejection sampling: draw below the largest multiple of span
  const std::uint64_t limit = (~std::uint64_t{0} / span) * span;
  std::uint64_t r;
  do {
    r = engine_();
  } while (r >= limit);
  return lo + static_cast<std::int64_t>(r % span);
}

double Rng::Normal(double mean, double stddev) {
  if (has_spare_) {
    has_spare_ = false;
    return mean + stddev * spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * Uniform01() - 1.0;
    v = 2.0 * Uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double k = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * k;
  has_spare_ = true;
  return mean + stddev * u * k;
}

Rng Rng::Fork(std::uint64_t stream_id) {
  // splitmix64 of (next draw ^ stream id): well-mixed seeds for the child streams
  std::uint64_t z = engine_() ^ (stream_id * 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return Rng(z ^ (z >> 31));
}

}  // namespace rampart
