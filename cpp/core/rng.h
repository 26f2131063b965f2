// A small, fully specified random generator (xoshiro256** seeded through splitmix64)
// so that a seed gives the same GA run, camera noise and simulated trial on every build
// and platform, independent of the standard library's distributions. In core because
// grasp (the GA) and sim (camera, realism, plant, trials) both draw from it.
//
// Two standard normals: normal() (Marsaglia's polar method), which the simulation draws
// from, and normal_ziggurat() (Marsaglia and Tsang's ziggurat, 256 layers), which the GA's
// mutation draws from: one 64-bit draw, a table look-up and a comparison in 98.8 % of the
// calls, against a log, a square root and a division per pair for the polar method.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace vgrasp {

namespace detail {

// The ziggurat of the standard normal density f(x) = exp(-x^2 / 2) (unnormalised): 255
// horizontal layers and a base, each of area kV. Layer i >= 1 spans widths [0, x[i]]
// between heights f(x[i]) and f(x[i + 1]) (x falls with i, x[256] = 0 at the top); the
// base is [0, R] x [0, f(R)] with the tail beyond R, its "width" x[0] = kV / f(R).
// kR and kV are Marsaglia and Tsang's constants for 256 layers; the tables are built at
// start-up from them (x[i + 1] = f^-1(kV / x[i] + f(x[i]))).
struct ZigguratNormal {
  static constexpr int kLayers = 256;
  static constexpr double kR = 3.6541528853610088;
  static constexpr double kV = 4.92867323399e-3;
  double x[kLayers + 1];
  double f[kLayers + 1];
  ZigguratNormal() {
    x[0] = kV / std::exp(-0.5 * kR * kR);
    x[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i)
      x[i + 1] = std::sqrt(-2.0 * std::log(kV / x[i] + std::exp(-0.5 * x[i] * x[i])));
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = std::exp(-0.5 * x[i] * x[i]);
  }
};

inline const ZigguratNormal kZiggurat;

}  // namespace detail

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) { reseed(seed); }
  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& w : s_) w = splitmix(x);
    has_spare_ = false;
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n).
  int below(int n) { return static_cast<int>(uniform() * n); }
  /// Standard normal (Marsaglia's polar method, both values used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double x, y, r2;
    do {
      x = 2.0 * uniform() - 1.0;
      y = 2.0 * uniform() - 1.0;
      r2 = x * x + y * y;
    } while (r2 >= 1.0 || r2 == 0.0);
    const double f = std::sqrt(-2.0 * std::log(r2) / r2);
    spare_ = y * f;
    has_spare_ = true;
    return x * f;
  }
  /// Standard normal by the ziggurat (see the file's comment). Its own sequence: it does
  /// not touch normal()'s spare value.
  double normal_ziggurat() {
    const detail::ZigguratNormal& z = detail::kZiggurat;
    for (;;) {
      const std::uint64_t u = next();
      const int i = static_cast<int>(u & 0xFF);                            // layer: the low 8 bits
      const std::uint64_t sign = (u & 0x100) << 55;                        // bit 8, as a double's sign bit
      const double x = static_cast<double>(u >> 11) * 0x1.0p-53 * z.x[i];  // the top 53 bits
      if (x < z.x[i + 1]) return signed_by(x, sign);  // inside the layer above's width: under the curve
      if (i == 0) {                                   // the tail beyond R (Marsaglia's method)
        double a, b;
        do {
          a = -std::log(1.0 - uniform()) / detail::ZigguratNormal::kR;
          b = -std::log(1.0 - uniform());
        } while (b + b < a * a);
        return signed_by(detail::ZigguratNormal::kR + a, sign);
      }
      const double y = z.f[i] + uniform() * (z.f[i + 1] - z.f[i]);  // the wedge: test against the curve
      if (y < std::exp(-0.5 * x * x)) return signed_by(x, sign);
    }
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // x >= 0 with its sign bit set where `sign` has bit 63: -x or x, as a bit operation (the
  // sign is random: a branch on it, or a multiplication by a selected -1, would be a miss
  // every other draw).
  static double signed_by(double x, std::uint64_t sign) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    b ^= sign;
    std::memcpy(&x, &b, sizeof b);
    return x;
  }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace vgrasp
