// Immersion-and-Invariance disturbance estimator (paper eqs. 5–7), with β1 = −Γ1 X, β2 = −Γ2 X.
//
//   δ̂  = η1 + Γ1 X,   δ̂' = η2 + Γ2 X
//   η̇1 = δ̂' − Γ1 (v R e1 + δ̂),   η̇2 = −Γ2 (v R e1 + δ̂)
//
// The errors z1 = δ − δ̂, z2 = δ̇ − δ̂' obey ż = A_Z z + B_Z δ̈, A_Z = [[−Γ1, I], [−Γ2, 0]] (eq. 7).
// No derivative of X is taken. Written in the estimates ξ = (δ̂, δ̂'), the same estimator reads
// ξ̇ = A_Z ξ + L w with L = [Γ1; Γ2] and w = Ẋ − v R e1 the residual velocity; the sampled-data
// form below integrates that linear system exactly over a step.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/matrix_exponential.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/so2.hpp"

#include <Eigen/Eigenvalues>

#include <array>
#include <complex>

namespace unicycle {

/// Gains Γ1, Γ2 of the estimator: symmetric positive definite 2x2 matrices.
template <class Scalar>
struct EstimatorGains {
  Matrix2<Scalar> gamma1 = Matrix2<Scalar>::Identity() * Scalar(0.5);
  Matrix2<Scalar> gamma2 = Matrix2<Scalar>::Identity() * Scalar(0.0625);

  /// Γ1 = γ1 I, Γ2 = γ2 I: error poles are the roots of s² + γ1 s + γ2.
  static EstimatorGains isotropic(Scalar gamma1, Scalar gamma2) {
    detail::requireGain("gamma1", gamma1);
    detail::requireGain("gamma2", gamma2);
    EstimatorGains g;
    g.gamma1 = Matrix2<Scalar>::Identity() * gamma1;
    g.gamma2 = Matrix2<Scalar>::Identity() * gamma2;
    return g;
  }
  /// The paper's Section 4: Γ1 = 0.5 I, Γ2 = 0.0625 I (double pole at −0.25).
  static EstimatorGains paper() { return isotropic(Scalar(0.5), Scalar(0.0625)); }
  /// The Controller's default: the paper's natural frequency (ω_n = √γ2 = 0.25 rad/s) at
  /// damping 1/√2, Γ1 = (√2/4) I, Γ2 = 0.0625 I: the position's noise reaches δ̂ through Γ1 X,
  /// and this Γ1 passes 1/√2 of what the paper's does (docs/comparison.md).
  static EstimatorGains robot() { return isotropic(Scalar(0.35355339059327373), Scalar(0.0625)); }

  /// A_Z = [[−Γ1, I], [−Γ2, 0]], eq. (7).
  Matrix4<Scalar> errorMatrix() const noexcept {
    Matrix4<Scalar> a = Matrix4<Scalar>::Zero();
    a.template topLeftCorner<2, 2>() = -gamma1;
    a.template topRightCorner<2, 2>() = Matrix2<Scalar>::Identity();
    a.template bottomLeftCorner<2, 2>() = -gamma2;
    return a;
  }

  /// Eigenvalues of A_Z (continuous-time error poles).
  std::array<std::complex<Scalar>, 4> poles() const;

  /// The first problem, or none: Γ1, Γ2 symmetric positive definite, their largest eigenvalues
  /// at most kLargestGain. Such gains make A_Z Hurwitz: z1 obeys z̈1 + Γ1 ż1 + Γ2 z1 = 0, a
  /// damped oscillator (SampledIIEstimator checks its discrete poles in its scalar type).
  [[nodiscard]] Problem validate() const noexcept {
    return detail::Check().gainMatrix("gamma1", gamma1).gainMatrix("gamma2", gamma2).problem();
  }
};

// The members that run an eigenvalue solver or a matrix exponential are defined out of the
// class: they run at configuration, not per step, and code that links the compiled library then
// calls its instantiation instead of instantiating Eigen's solvers again (most of a translation
// unit's compile time).
template <class Scalar>
std::array<std::complex<Scalar>, 4> EstimatorGains<Scalar>::poles() const {
  Eigen::EigenSolver<Matrix4<Scalar>> solver(errorMatrix(), false);
  std::array<std::complex<Scalar>, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = solver.eigenvalues()[i];
  return out;
}

/// Continuous-time I&I estimator. Holds η = (η1, η2); its derivative is exposed so that a
/// simulation can integrate it together with the plant.
template <class Scalar_>
class IIEstimator {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using State = Vector4<Scalar>;
  using Gains = EstimatorGains<Scalar>;

  explicit IIEstimator(const Gains& gains = Gains::paper()) : gains_(gains) {
    detail::require(gains_.validate());
    reset(Vector::Zero());
  }

  const Gains& gains() const noexcept { return gains_; }

  /// η1(0) = δ̂0 − Γ1 X0, η2(0) = δ̂'0 − Γ2 X0, so that the estimates start at the prior.
  void reset(const Vector& position, const Vector& disturbance_prior = Vector::Zero(),
             const Vector& rate_prior = Vector::Zero()) {
    detail::requireFinite("position", position);
    detail::requireFinite("disturbance_prior", disturbance_prior);
    detail::requireFinite("rate_prior", rate_prior);
    eta_ = initialState(position, disturbance_prior, rate_prior);
  }

  State initialState(const Vector& position, const Vector& disturbance_prior = Vector::Zero(),
                     const Vector& rate_prior = Vector::Zero()) const noexcept {
    State eta;
    eta.template head<2>() = disturbance_prior - gains_.gamma1 * position;
    eta.template tail<2>() = rate_prior - gains_.gamma2 * position;
    return eta;
  }

  const State& state() const noexcept { return eta_; }
  void setState(const State& eta) {
    detail::requireFinite("eta", eta);
    eta_ = eta;
  }

  /// δ̂ = η1 − β1(X) = η1 + Γ1 X.
  Vector disturbance(const State& eta, const Vector& position) const noexcept {
    return eta.template head<2>() + gains_.gamma1 * position;
  }
  /// δ̂' = η2 − β2(X) = η2 + Γ2 X.
  Vector disturbanceRate(const State& eta, const Vector& position) const noexcept {
    return eta.template tail<2>() + gains_.gamma2 * position;
  }
  Vector disturbance(const Vector& position) const noexcept { return disturbance(eta_, position); }
  Vector disturbanceRate(const Vector& position) const noexcept { return disturbanceRate(eta_, position); }

  /// η̇ at (η, X) for the applied velocity command v R e1 (eq. 6).
  State derivative(const State& eta, const Vector& position, const Vector& commanded_velocity) const noexcept {
    const Vector predicted = commanded_velocity + disturbance(eta, position);  // v R e1 + δ̂
    State d;
    d.template head<2>() = disturbanceRate(eta, position) - gains_.gamma1 * predicted;
    d.template tail<2>() = -gains_.gamma2 * predicted;
    return d;
  }
  State derivative(const Vector& position, const Vector& commanded_velocity) const noexcept {
    return derivative(eta_, position, commanded_velocity);
  }

 private:
  Gains gains_;
  State eta_;
};

/// Sampled-data I&I estimator for a controller running at a fixed period h with the command
/// held constant over each period (zero-order hold).
///
/// Over one period the command moves the robot by D = v ∫₀ʰ R_k exp(r s) e1 ds, computed exactly
/// for the held (v, r) from the heading measured at the start of the period. The mean residual
/// velocity w̄ = (X_{k+1} − X_k − D)/h equals δ exactly when δ is constant, even while the robot
/// turns. The estimates ξ = (δ̂, δ̂') then follow the exact discretisation of ξ̇ = A_Z ξ + L w:
///
///   ξ_{k+1} = Φ ξ_k + Ψ L w̄,   Φ = exp(A_Z h),   Ψ = ∫₀ʰ exp(A_Z s) ds.
///
/// For constant δ the error obeys z_{k+1} = Φ z_k: poles exp(λ_i h), inside the unit circle for
/// every h > 0, and zero steady-state error at any h.
template <class Scalar_>
class SampledIIEstimator {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using State = Vector4<Scalar>;
  using Gains = EstimatorGains<Scalar>;
  using Rotation = SO2<Scalar>;

  /// Throws std::invalid_argument naming the gain or the period when they are not valid or give
  /// a transition that is not finite or not stable in this scalar type.
  SampledIIEstimator(const Gains& gains, Scalar period);

  const Gains& gains() const noexcept { return gains_; }
  Scalar period() const noexcept { return period_; }
  /// Φ = exp(A_Z h): the error transition over one period for constant δ.
  const Matrix4<Scalar>& transition() const noexcept { return transition_; }
  /// G = Ψ L / h: the update is ξ ← Φ ξ + G (X_k − X_{k−1} − v ∫ R e1), with Ψ = ∫₀ʰ exp(A_Z s) ds.
  const Eigen::Matrix<Scalar, 4, 2>& inputGain() const noexcept { return input_gain_; }

  /// Eigenvalues of Φ, i.e. exp(λ_i h) for the continuous poles λ_i.
  std::array<std::complex<Scalar>, 4> discretePoles() const;

  /// Starts from the measured pose with the given prior estimates.
  void reset(const Vector& position, const Rotation& heading, const Vector& disturbance_prior = Vector::Zero(),
             const Vector& rate_prior = Vector::Zero()) {
    detail::requireFinite("position", position);
    detail::requireFinite("disturbance_prior", disturbance_prior);
    detail::requireFinite("rate_prior", rate_prior);
    position_ = position;
    heading_ = heading;
    // Fixed-size halves (GCC 12 warns, wrongly, on the comma initializer's dynamic blocks).
    estimate_.template head<2>() = disturbance_prior;
    estimate_.template tail<2>() = rate_prior;
  }

  /// Takes the pose as the new start of a period without touching the estimates: for a
  /// controller resuming after a rejected measurement, when the command held since the last
  /// accepted one is not known.
  Status rebase(const Vector& position, const Rotation& heading) noexcept {
    if (!detail::allFinite(position) || !std::isfinite(heading.cos()) || !std::isfinite(heading.sin()))
      return Status::kNonFiniteInput;
    position_ = position;
    heading_ = heading;
    return Status::kOk;
  }

  /// One period: the new measured pose, and the command (v, r) that was held over the period
  /// that just ended. A non-finite input returns kNonFiniteInput and changes nothing; finite
  /// input whose new estimate would leave the library's range (kLargestMagnitude) returns
  /// kOutOfRange and changes nothing either.
  UNICYCLE_HOT_INLINE Status update(const Vector& position, const Rotation& heading, Scalar speed,
                                    Scalar yaw_rate) noexcept {
    if (!detail::allFiniteScalars<Scalar>({position.x(), position.y(), heading.cos(), heading.sin(), speed, yaw_rate}))
      return Status::kNonFiniteInput;
    return update(detail::CheckedInputs{}, position, heading, speed, yaw_rate);
  }

  /// update() for a caller that has checked the inputs finite.
  UNICYCLE_HOT_INLINE Status update(detail::CheckedInputs, const Vector& position, const Rotation& heading,
                                    Scalar speed, Scalar yaw_rate) noexcept {
    State next;
    const Status status = propose(position, speed, yaw_rate, next);
    if (status == Status::kOk) accept(next, position, heading);
    return status;
  }

  /// The estimate update() would reach from finite inputs, in `next`, without taking it: for a
  /// caller that commits a step only once all of it is in range (the Controller). kOutOfRange
  /// when it leaves the library's range.
  UNICYCLE_HOT_INLINE Status propose(const Vector& position, Scalar speed, Scalar yaw_rate,
                                     State& next) const noexcept {
    const Vector commanded = speed * arcIntegral(heading_, yaw_rate, period_).forward;
    const Vector residual = position - position_ - commanded;  // = h w̄
    propagate(estimate_, residual.x(), residual.y(), next);
    return detail::allInRange<Scalar>({next(0), next(1), next(2), next(3)}) ? Status::kOk : Status::kOutOfRange;
  }

  /// Φ x + G (wx, wy), the observer's sampled step from x with the input h w̄ = (wx, wy), into
  /// `next` (not aliasing x: a State or a column of one), row by row on scalars, each row stored
  /// where it is read (docs/performance.md).
  template <class Column, class Destination>
  UNICYCLE_HOT_INLINE void propagate(const Column& x, Scalar wx, Scalar wy, Destination&& next) const noexcept {
    const Scalar x0 = x(0), x1 = x(1), x2 = x(2), x3 = x(3);
    Scalar row[4];
    for (int i = 0; i < 4; ++i)
      row[i] = transition_(i, 0) * x0 + transition_(i, 1) * x1 + transition_(i, 2) * x2 + transition_(i, 3) * x3 +
               input_gain_(i, 0) * wx + input_gain_(i, 1) * wy;
    for (int i = 0; i < 4; ++i) next(i) = row[i];  // after all are computed: a store could alias x or Φ
  }

  /// True when Φ and G couple no x with a y (diagonal Γ1 and Γ2: each axis is observed alone).
  bool axesDecoupled() const noexcept {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j)
        if ((i + j) % 2 == 1 && transition_(i, j) != 0) return false;
      for (int j = 0; j < 2; ++j)
        if ((i + j) % 2 == 1 && input_gain_(i, j) != 0) return false;
    }
    return true;
  }

  /// Takes an estimate from propose() with the pose it was made from.
  UNICYCLE_HOT_INLINE void accept(const State& next, const Vector& position, const Rotation& heading) noexcept {
    estimate_ = next;
    position_ = position;
    heading_ = heading;
  }

  /// Everything the estimator remembers between periods, to checkpoint and restore it.
  struct Snapshot {
    State estimate;   ///< (δ̂, δ̂')
    Vector position;  ///< the pose at the start of the current period
    Rotation heading;
  };
  Snapshot snapshot() const noexcept { return {estimate_, position_, heading_}; }
  void restore(const Snapshot& s) {
    detail::requireFinite("estimate", s.estimate);
    detail::requireFinite("position", s.position);
    detail::requireFinite("heading", s.heading.matrix());
    estimate_ = s.estimate;
    position_ = s.position;
    heading_ = s.heading;
  }

  /// Puts back a snapshot this estimator took itself (no checks: for a caller undoing a step).
  void restoreUnchecked(const Snapshot& s) noexcept {
    estimate_ = s.estimate;
    position_ = s.position;
    heading_ = s.heading;
  }

  Vector disturbance() const noexcept { return estimate_.template head<2>(); }
  Vector disturbanceRate() const noexcept { return estimate_.template tail<2>(); }
  /// (δ̂, δ̂').
  const State& estimate() const noexcept { return estimate_; }
  /// The I&I state η = (δ̂ − Γ1 X, δ̂' − Γ2 X) at the last measured position.
  State eta() const noexcept {
    State eta;
    eta.template head<2>() = disturbance() - gains_.gamma1 * position_;
    eta.template tail<2>() = disturbanceRate() - gains_.gamma2 * position_;
    return eta;
  }

 private:
  Gains gains_;
  Scalar period_;
  Matrix4<Scalar> transition_;
  Eigen::Matrix<Scalar, 4, 2> input_gain_;  // Ψ L / h
  State estimate_;
  Vector position_;
  Rotation heading_;
};

template <class Scalar>
SampledIIEstimator<Scalar>::SampledIIEstimator(const Gains& gains, Scalar period) : gains_(gains), period_(period) {
  detail::require(gains_.validate());
  detail::requirePositive("period", period);
  // exp([[A_Z, L], [0, 0]] h) = [[Φ, Ψ L], [0, I]].
  Eigen::Matrix<double, 6, 6> augmented = Eigen::Matrix<double, 6, 6>::Zero();
  augmented.template topLeftCorner<4, 4>() = gains_.errorMatrix().template cast<double>();
  augmented.template block<2, 2>(0, 4) = gains_.gamma1.template cast<double>();
  augmented.template block<2, 2>(2, 4) = gains_.gamma2.template cast<double>();
  const Eigen::Matrix<double, 6, 6> e = detail::exponential<6>(augmented * double(period));
  transition_ = e.template topLeftCorner<4, 4>().template cast<Scalar>();
  input_gain_ = (e.template topRightCorner<4, 2>() / double(period)).template cast<Scalar>();
  // Gains and period that are each valid can still give a transition that is not finite, or
  // poles that round onto the unit circle (γ h below rounding): such an estimator would not
  // converge or would overflow, so it is refused.
  if (!detail::allFinite(transition_) || !detail::allFinite(input_gain_))
    detail::fail("gamma1/gamma2", "with period " + detail::toText(period) +
                                      " give a transition exp(A_Z h) that is not finite in this scalar type");
  if (!detail::powersDecay<4>(transition_))
    detail::fail("gamma1/gamma2", "with period " + detail::toText(period) +
                                      " give discrete poles on or outside the unit circle in this scalar type");
  reset(Vector::Zero(), Rotation());
}

template <class Scalar>
std::array<std::complex<Scalar>, 4> SampledIIEstimator<Scalar>::discretePoles() const {
  Eigen::EigenSolver<Matrix4<Scalar>> solver(transition_, false);
  std::array<std::complex<Scalar>, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = solver.eigenvalues()[i];
  return out;
}

using EstimatorGainsd = EstimatorGains<double>;
using EstimatorGainsf = EstimatorGains<float>;
using IIEstimatord = IIEstimator<double>;
using IIEstimatorf = IIEstimator<float>;
using SampledIIEstimatord = SampledIIEstimator<double>;
using SampledIIEstimatorf = SampledIIEstimator<float>;

}  // namespace unicycle
