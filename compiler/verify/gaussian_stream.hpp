// A reproducible stream of standard normal numbers from a 64-bit seed.
//
// Purpose
//   Band-limited noise for regression tests must be the same on every machine, compiler and
//   standard library; std::normal_distribution is not (its algorithm is unspecified), so the
//   generator is written out here.
//
// Method
//   Uniform bits from splitmix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number
//   generators", OOPSLA 2014; constants as in Vigna's reference implementation): a Weyl sequence
//   s += 0x9e3779b97f4a7c15 followed by a bijective mixing function. A uniform double in [0, 1)
//   takes the top 53 bits times 2^-53. Normal pairs by the Box-Muller transform
//   (Box, Muller, Ann. Math. Statist. 29, 1958):  z0 = r cos θ, z1 = r sin θ with
//   r = sqrt(-2 ln u1), θ = 2π u2, u1 in (0, 1] so that the logarithm is finite.
//
// Numerical aspects
//   The integer part is bit-exact everywhere. The doubles depend on log, sqrt, cos and sin,
//   which glibc rounds correctly in practice; a libm that differs in the last bit changes a
//   sample by about 1 ulp, far below any tolerance a regression uses.
#pragma once

#include <cstdint>

namespace rtmor {

class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed) : state_(seed) {}

  // The next 64 uniform bits (splitmix64).
  std::uint64_t next_bits();

  // The next uniform number in [0, 1).
  double next_uniform();

  // The next standard normal number (mean 0, variance 1).
  double next_normal();

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace rtmor
