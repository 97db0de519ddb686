#pragma once
// Counter-based random numbers for the simulator: every draw is a pure function of (seed, stream, index),
// so a frame's noise or a telemetry sample's noise never depends on what was drawn before it. This is what
// makes the simulated robot deterministic however often and in whatever order it is asked for data.
//   double n = ers::sim::hash_gauss(seed, streams::kUltrasonic, sample_index);
//   Rng rng(seed, streams::kScenario);  double d = rng.uniform(1.0, 3.0);

#include <cmath>
#include <cstdint>
#include <vector>

namespace ers::sim {

/// Stream identifiers so draws for different purposes never collide.
namespace streams {
constexpr std::uint64_t kScenario = 1;
constexpr std::uint64_t kFrameNoise = 2;
constexpr std::uint64_t kUltrasonic = 3;
constexpr std::uint64_t kInfrared = 4;
constexpr std::uint64_t kGyro = 5;
constexpr std::uint64_t kGyroBias = 6;
constexpr std::uint64_t kAttitude = 7;
constexpr std::uint64_t kDataset = 8;
}  // namespace streams

/// SplitMix64 finaliser: a good 64-bit mixing function.
constexpr std::uint64_t mix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

constexpr std::uint64_t hash64(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    return mix64(mix64(mix64(seed) ^ (stream * 0xd1b54a32d192ed03ULL)) ^ index);
}

/// Uniform in [0, 1) from 53 random bits.
inline double to_unit(std::uint64_t bits) {
    return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

inline double hash_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    return to_unit(hash64(seed, stream, index));
}

/// Standard normal (Box-Muller on two counter-based uniforms).
inline double hash_gauss(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    const double u1 = 1.0 - hash_uniform(seed, stream, 2 * index);  // (0, 1]
    const double u2 = hash_uniform(seed, stream, 2 * index + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

/// A sequential generator over one (seed, stream): draw k is hash(seed, stream, k). Portable and cheap to
/// copy; used where a sequence of draws is natural (randomising a scenario).
class Rng {
  public:
    explicit Rng(std::uint64_t seed, std::uint64_t stream = streams::kScenario)
        : seed_(seed), stream_(stream) {}
    std::uint64_t next() { return hash64(seed_, stream_, counter_++); }
    double uniform() { return to_unit(next()); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Integer in [lo, hi] inclusive.
    int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }
    bool chance(double p) { return uniform() < p; }
    double gauss(double mean = 0.0, double sigma = 1.0) {
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
    template <typename T>
    const T& pick(const std::vector<T>& items) {
        return items[static_cast<std::size_t>(integer(0, static_cast<int>(items.size()) - 1))];
    }
    /// An independent child generator (e.g. one per frame of a data set).
    Rng fork(std::uint64_t index) const {
        return Rng(hash64(seed_, stream_, 0x5eed0000ULL + index), stream_);
    }

  private:
    std::uint64_t seed_;
    std::uint64_t stream_;
    std::uint64_t counter_ = 0;
};

}  // namespace ers::sim
