// The discrete algebraic Riccati equation and the discrete-time LQR gain.
//
//   P = Aᵀ P A − Aᵀ P B (R + Bᵀ P B)⁻¹ Bᵀ P A + Q,    K = (R + Bᵀ P B)⁻¹ Bᵀ P A,
//
// solved by the structure-preserving doubling algorithm (Chu, Fan, Lin, Wang, "Structure-
// preserving algorithms for periodic discrete-time algebraic Riccati equations", 2004): with
// A₀ = A, G₀ = B R⁻¹ Bᵀ, H₀ = Q and W = I + G_k H_k,
//
//   A_{k+1} = A_k W⁻¹ A_k,   G_{k+1} = G_k + A_k W⁻¹ G_k A_kᵀ,   H_{k+1} = H_k + A_kᵀ H_k W⁻¹ A_k,
//
// H_k converges quadratically to the stabilising solution P when (A, B) is stabilisable and
// (A, Q^½) detectable. Fixed-size Eigen throughout: no allocation.
#pragma once

#include "unicycle/common.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace unicycle {

/// The stabilising solution P of the DARE for fixed-size A (n×n), B (n×m), Q (n×n, symmetric
/// positive semidefinite) and R (m×m, symmetric positive definite). Throws std::invalid_argument
/// naming the argument when R is not positive definite or an input is not finite, and
/// std::runtime_error when the iteration does not converge (no stabilising solution).
template <class Scalar, int N, int M>
Eigen::Matrix<Scalar, N, N> solveDare(const Eigen::Matrix<Scalar, N, N>& a, const Eigen::Matrix<Scalar, N, M>& b,
                                      const Eigen::Matrix<Scalar, N, N>& q, const Eigen::Matrix<Scalar, M, M>& r) {
  using MatN = Eigen::Matrix<Scalar, N, N>;
  detail::requireFinite("A", a);
  detail::requireFinite("B", b);
  detail::requireFinite("Q", q);
  detail::requireFinite("R", r);
  const Eigen::LLT<Eigen::Matrix<Scalar, M, M>> r_llt(r);
  if (r_llt.info() != Eigen::Success || !((r - r.transpose()).cwiseAbs().maxCoeff() <= Scalar(0)))
    detail::fail("R", "must be symmetric positive definite");
  if (!((q - q.transpose()).cwiseAbs().maxCoeff() <= Scalar(0))) detail::fail("Q", "must be symmetric");
  MatN ak = a;
  MatN g = b * r_llt.solve(b.transpose());
  MatN h = q;
  const Scalar tolerance = std::numeric_limits<Scalar>::epsilon() * Scalar(100);
  for (int k = 0; k < 100; ++k) {
    const Eigen::PartialPivLU<MatN> w(MatN::Identity() + g * h);
    const MatN w_a = w.solve(ak);  // W⁻¹ A_k
    const MatN w_g = w.solve(g);   // W⁻¹ G_k
    const MatN h_next = h + ak.transpose() * h * w_a;
    g = g + ak * w_g * ak.transpose();
    ak = ak * w_a;
    const Scalar change = (h_next - h).norm(), size = h_next.norm();
    h = (h_next + h_next.transpose()) / 2;
    if (!std::isfinite(size)) break;
    if (change <= tolerance * size) return h;
  }
#ifdef UNICYCLE_NO_EXCEPTIONS
  detail::raise(Problem("solveDare", Requirement::kOther).withText("has no stabilising solution"));
#else
  throw std::runtime_error("solveDare: no stabilising solution (is (A, B) stabilisable and (A, Q) detectable?)");
#endif
}

/// The discrete-time LQR gain K = (R + Bᵀ P B)⁻¹ Bᵀ P A for u = −K x.
template <class Scalar, int N, int M>
Eigen::Matrix<Scalar, M, N> lqrGain(const Eigen::Matrix<Scalar, N, N>& a, const Eigen::Matrix<Scalar, N, M>& b,
                                    const Eigen::Matrix<Scalar, N, N>& q, const Eigen::Matrix<Scalar, M, M>& r) {
  const Eigen::Matrix<Scalar, N, N> p = solveDare<Scalar, N, M>(a, b, q, r);
  return (r + b.transpose() * p * b).llt().solve(b.transpose() * p * a);
}

}  // namespace unicycle
