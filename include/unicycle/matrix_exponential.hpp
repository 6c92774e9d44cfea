// The matrix functions the sampled estimators are discretised with: exp(A) of a small fixed-size
// matrix, and whether a transition's powers decay (its poles inside the unit circle, checked
// without an eigenvalue solver). Both run at configuration. With UNICYCLE_COMPACT_EXPONENTIAL
// (firmware, docs/guide/firmware.md) exp(A) is a Taylor series instead of Eigen's Padé
// approximants: the same matrix to rounding, in a fifth of the flash.
#pragma once

#include <Eigen/Core>
#ifndef UNICYCLE_COMPACT_EXPONENTIAL
#include <unsupported/Eigen/MatrixFunctions>
#endif

#include <cmath>
#include <limits>

namespace unicycle::detail {

/// exp(a) by scaling and squaring (Moler and Van Loan, "Nineteen dubious ways to compute the
/// exponential of a matrix, twenty-five years later", SIAM Review 45(1), 2003, method 3):
/// a / 2^s with ‖a / 2^s‖₁ ≤ 1/2, its Taylor series to degree 18 in Horner's form (the remainder
/// below 1e-22 of the sum), then s squarings. A matrix with an entry that is not finite gives
/// NaN entries.
template <int N>
Eigen::Matrix<double, N, N> taylorExponential(Eigen::Matrix<double, N, N> a) {
  using Matrix = Eigen::Matrix<double, N, N>;
  const double norm = a.cwiseAbs().colwise().sum().maxCoeff();
  if (!std::isfinite(norm)) return Matrix::Constant(std::numeric_limits<double>::quiet_NaN());
  int squarings = 0;
  for (double n = norm; n > 0.5; n /= 2) ++squarings;
  a /= std::ldexp(1.0, squarings);
  Matrix e = Matrix::Identity();
  for (int k = 18; k >= 1; --k) e = Matrix::Identity() + (a * e) / double(k);
  for (int i = 0; i < squarings; ++i) e = e * e;
  return e;
}

/// exp(a): Eigen's MatrixExponential, or taylorExponential with UNICYCLE_COMPACT_EXPONENTIAL.
template <int N>
Eigen::Matrix<double, N, N> exponential(const Eigen::Matrix<double, N, N>& a) {
#ifdef UNICYCLE_COMPACT_EXPONENTIAL
  return taylorExponential<N>(a);
#else
  return a.exp();
#endif
}

/// Whether phi^n → 0, i.e. every eigenvalue of phi lies inside the unit circle, in Scalar's
/// arithmetic: phi squared until the largest row sum of |phi^(2^j)| is below 1/2 (then the
/// spectral radius is below 1), for up to 2^64 steps. Transitions whose poles round onto the
/// circle never get there.
template <int N, class Scalar>
bool powersDecay(Eigen::Matrix<Scalar, N, N> phi) {
  for (int j = 0; j < 64; ++j) {
    const Scalar norm = phi.cwiseAbs().rowwise().sum().maxCoeff();
    if (!std::isfinite(norm)) return false;
    if (norm < Scalar(0.5)) return true;
    phi = (phi * phi).eval();
  }
  return false;
}

}  // namespace unicycle::detail
