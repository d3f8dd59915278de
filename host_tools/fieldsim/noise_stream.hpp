// NoiseStream: counter-based pseudo-random numbers for the field simulator. Host only.
//
// Every disturbance (sensor noise, bias walks, turbulence, GPS error) draws from a stream keyed
// by (scenario seed, subsystem id) and indexed by the sample number of its own fixed-rate clock.
// A value is a pure function of (seed, stream, index), so the same scenario + seed regenerates the
// same disturbance sequence whatever the vehicle does: re-flying a mission with an event disabled
// ("what-if fidelity") sees the same wind and the same noise at the same times. Nothing here
// depends on how often a caller asks.
//
// Complexity O(1) per draw; allocates nothing; callable from any thread (no state).
#pragma once
#include <cmath>
#include <cstdint>

namespace rvp::fieldsim {

// Stream ids: one per subsystem. Changing one changes that subsystem's sequence only.
enum class StreamId : uint64_t {
  kTurbulence = 1,
  kGyro = 2,
  kAccel = 3,
  kGps = 4,
  kBaro = 5,
  kMag = 6,
  kRange = 7,
  kPlant = 8,
};

class NoiseStream {
 public:
  NoiseStream() = default;
  NoiseStream(uint64_t seed, StreamId stream) noexcept
      : key_(mix(seed ^ (static_cast<uint64_t>(stream) * 0x9E3779B97F4A7C15ULL))) {}

  // Uniform in [0, 1) for sample `index` and sub-channel `ch` (e.g. axis).
  double uniform(uint64_t index, uint32_t ch = 0) const noexcept {
    const uint64_t h = mix(key_ ^ mix(index * 0xD1B54A32D192ED03ULL + ch));
    return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
  }

  // Standard normal for sample `index`, sub-channel `ch` (Box-Muller on two uniforms).
  double gaussian(uint64_t index, uint32_t ch = 0) const noexcept { return gaussian_pair(index, ch).a; }

  // Two independent standard normals for sample `index`, channel pair `pair` (both Box-Muller
  // outputs of uniforms 2*pair, 2*pair+1; .a equals gaussian(index, pair)). Half the cost of two
  // gaussian() calls: callers with several axes per sample draw pairs (the simulator's hot path).
  struct Pair {
    double a, b;
  };
  Pair gaussian_pair(uint64_t index, uint32_t pair) const noexcept {
    const double u1 = uniform(index, 2U * pair);
    const double u2 = uniform(index, 2U * pair + 1U);
    const double r = std::sqrt(-2.0 * std::log(1.0 - u1));
    const double th = 6.283185307179586 * u2;
    return Pair{r * std::cos(th), r * std::sin(th)};
  }

 private:
  // SplitMix64 finaliser: a bijective 64-bit mix.
  static uint64_t mix(uint64_t z) noexcept {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  uint64_t key_ = 0;
};

}  // namespace rvp::fieldsim
