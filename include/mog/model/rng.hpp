#pragma once
// A small seeded random generator whose stream is the same on every platform and
// standard library (std::uniform_*_distribution is not), so seeded results reproduce.

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <utility>

namespace mog::model {

/// xoshiro256** seeded through SplitMix64. Copyable value type; no global state.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (std::uint64_t& s : state_) {
      seed += 0x9e3779b97f4a7c15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      s = z ^ (z >> 31);
    }
  }

  /// The four words of the generator's state, to save a stream and resume it later.
  using State = std::array<std::uint64_t, 4>;

  /// The generator at a saved state (state()): it continues that stream. The all-zero
  /// state, which xoshiro never reaches, is refused: std::invalid_argument.
  static Rng from_state(const State& s) {
    if (s == State{}) throw std::invalid_argument("Rng::from_state: the all-zero state");
    Rng r(0);
    r.state_ = s;
    return r;
  }

  [[nodiscard]] State state() const { return state_; }

  /// Next 64 random bits.
  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0: modulo with rejection of the biased top range.
  std::uint64_t below(std::uint64_t n) {
    for (;;) {
      const std::uint64_t x = next();
      const std::uint64_t r = x % n;
      if (x - r <= ~std::uint64_t{0} - (n - 1)) return r;
    }
  }
  /// Fisher-Yates shuffle.
  template <typename T>
  void shuffle(std::span<T> items) {
    for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[below(i)]);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State state_{};
};

}  // namespace mog::model
