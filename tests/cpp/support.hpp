// Shared helpers for the GoogleTest suite: scalar types, tolerances, seeded randomness.
#pragma once

#include <gtest/gtest.h>
#include <unicycle/unicycle.hpp>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace unicycle::test {

// Every typed test runs for double and float. A build that only re-checks memory and undefined
// behaviour (the sanitizer build of the test command) may run double alone: the float cases are
// the same code paths at another width, and the release build runs them.
#if defined(UNICYCLE_TEST_DOUBLE_ONLY)
using Scalars = ::testing::Types<double>;
#else
using Scalars = ::testing::Types<double, float>;
/// Set where float runs: tests written for float alone are compiled only then.
#define UNICYCLE_TEST_FLOAT 1
#endif

/// Per-scalar tolerances (manif's convention: 1e-8 double, 1e-4 float).
template <class Scalar>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double value = 1e-8;
};
template <>
struct Tol<float> {
  static constexpr float value = 1e-4f;
};

/// A per-scalar threshold: the first for double, the second for float.
template <class Scalar>
constexpr Scalar pick(double for_double, double for_float) {
  return static_cast<Scalar>(std::is_same_v<Scalar, double> ? for_double : for_float);
}

/// Number of random cases; UNICYCLE_TEST_CASES overrides it, UNICYCLE_TEST_CASE_SCALE scales it
/// (the sanitizer run: a quarter).
inline int randomCases(int fallback = 1000) {
  if (const char* env = std::getenv("UNICYCLE_TEST_CASES")) return std::max(1, std::atoi(env));
  if (const char* env = std::getenv("UNICYCLE_TEST_CASE_SCALE"))
    return std::max(1, static_cast<int>(fallback * std::atof(env)));
  return fallback;
}

/// Noise of standard deviation `sigma`, the same on every platform: the sum of 12 uniforms of
/// the (fully specified) mt19937, less 6 (Irwin-Hall: mean 0, variance 1, within ±6). Each uniform
/// and their sum are exact in double; std::normal_distribution's numbers depend on the
/// platform's libm and long double.
class PortableNoise {
 public:
  PortableNoise(std::uint32_t seed, double sigma) : random_(seed), sigma_(sigma) {}
  double operator()() {
    double sum = 0;
    for (int i = 0; i < 12; ++i) sum += (double(random_()) + 0.5) * 0x1p-32;
    return sigma_ * (sum - 6);
  }
  void seed(std::uint32_t seed) { random_.seed(seed); }

 private:
  std::mt19937 random_;
  double sigma_;
};

// The thresholds live in tests/scenario_claims.txt, shared with the pytest suite.
inline double claim(const std::string& key) {
  static const std::map<std::string, double> claims = [] {
    std::map<std::string, double> out;
    std::ifstream in(UNICYCLE_SCENARIO_CLAIMS);
    std::string line;
    while (std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      std::istringstream words(line);
      std::string name;
      double value;
      if (words >> name >> value) out[name] = value;
    }
    return out;
  }();
  const auto it = claims.find(key);
  if (it == claims.end()) throw std::runtime_error("no claim " + key + " in " UNICYCLE_SCENARIO_CLAIMS);
  return it->second;
}

/// The square of side 1.5 m as a path of five poses, timed at 0.3 m/s, 0.3 m/s² and 0.2 m/s²
/// centripetal (driven backwards when `reversed`).
inline Trajectoryd squarePathTrajectory(bool reversed = false) {
  const std::vector<Pose<double>> square{{{0, 0}, SO2d(0)},
                                         {{1.5, 0}, SO2d(M_PI / 2)},
                                         {{1.5, 1.5}, SO2d(M_PI)},
                                         {{0, 1.5}, SO2d(-M_PI / 2)},
                                         {{0, 0}, SO2d(0)}};
  TrajectoryConstraintsd c;
  c.max_speed = 0.3;
  c.max_acceleration = 0.3;
  c.max_deceleration = 0.3;
  c.max_centripetal_acceleration = 0.2;
  c.reversed = reversed;
  return Trajectoryd(square, c);
}

class Random {
 public:
  explicit Random(unsigned seed) : engine_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine_); }
  Eigen::Vector2d vector(double a, double b) { return {uniform(a, b), uniform(a, b)}; }
  /// A symmetric positive definite 2x2 matrix with eigenvalues in [lo, hi].
  Eigen::Matrix2d spd(double lo, double hi) {
    const double a = uniform(-M_PI, M_PI);
    Eigen::Matrix2d q;
    q << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const Eigen::Vector2d d(uniform(lo, hi), uniform(lo, hi));
    Eigen::Matrix2d m = q * d.asDiagonal() * q.transpose();
    m(1, 0) = m(0, 1);  // exactly symmetric
    return m;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace unicycle::test
