#pragma once
// Random inputs for property tests, from a seeded generator so failures repeat.
#include <random>

#include "core/vec.hpp"

namespace raystep::test {

// A direction uniform on the unit sphere (a normalised Gaussian vector).
inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const Vec3 v{g(rng), g(rng), g(rng)};
    const double len = glm::length(v);
    if (len > 1e-3) return v / len;
  }
}

}  // namespace raystep::test
