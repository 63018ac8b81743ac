// Deterministic random numbers for every random choice (all from --seed):
// each stream is keyed by (seed, purpose, entity ids) through a hash, so the
// streams of neighbouring entities or of two purposes are unrelated, and the
// numbers are the same on every standard library (own mappings from the
// engine's bits, no std::*_distribution).
#pragma once

#include <cstdint>
#include <random>

namespace inkflow {

/// SplitMix64's finaliser: a bijective mix of 64 bits (Steele et al. 2014).
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The key of one random stream: the seed, what it is for (a constant per
/// use) and the entity ids it belongs to, each folded in by mix64.
template <class... Ids>
constexpr std::uint64_t stream_key(std::uint64_t seed, std::uint64_t purpose, Ids... ids) {
  std::uint64_t h = mix64(seed ^ mix64(purpose));
  ((h = mix64(h ^ static_cast<std::uint64_t>(ids))), ...);
  return h;
}

/// A number in [0, 1) from a key's top 53 bits.
inline double key_uniform(std::uint64_t key) {
  return static_cast<double>(key >> 11) * (1.0 / 9007199254740992.0);
}

/// A stream of numbers from one key (std::mt19937_64, whose sequence the
/// C++ standard fixes), mapped by hand so every library gives the same.
class RandomStream {
 public:
  explicit RandomStream(std::uint64_t key) : g_(key) {}
  /// Uniform in [a, b).
  double uniform(double a = 0.0, double b = 1.0) {
    const double u = static_cast<double>(g_() >> 11) * (1.0 / 9007199254740992.0);
    return a + (b - a) * u;
  }
  /// An integer in [a, b].
  int integer(int a, int b) { return a + static_cast<int>(uniform() * (b - a + 1)) % (b - a + 1); }
  bool chance(double p) { return uniform() < p; }
  /// Normal with mean and standard deviation sigma (Box–Muller, both values used).
  double normal(double mean = 0.0, double sigma = 1.0);

 private:
  std::mt19937_64 g_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace inkflow
