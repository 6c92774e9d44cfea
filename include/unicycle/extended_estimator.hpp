// The estimates beyond the paper's disturbance model (EstimatorModel, estimates.hpp) from the
// poses a sampled-data controller measures: a regression on the drift observer's prediction error
// with a normalised gradient per component. docs/design-notes.md derives it.
#pragma once

#include "unicycle/common.hpp"
#include "unicycle/estimates.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/extended_estimator_state.hpp"
#include "unicycle/measured_turn.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace unicycle {

/// The sampled-data estimator of EstimatorModel (docs/design-notes.md, "The extended
/// estimator"): each component can be switched on or off; holding it (a fault, a known loss of
/// traction) keeps every estimate and re-anchors on each new pose. Its step is forced inline
/// into the Controller's period with the extended estimates (Controller::advanceExtended).
template <class Scalar_>
class SampledExtendedEstimator {
 public:
  using Scalar = Scalar_;
  using Vector = Vector2<Scalar>;
  using Rotation = SO2<Scalar>;
  using Model = EstimatorModel<Scalar>;
  using Estimate = DisturbanceEstimate<Scalar>;

  /// Everything it remembers between periods (extended_estimator_state.hpp).
  using Snapshot = ExtendedEstimatorState<Scalar>;

  SampledExtendedEstimator(const EstimatorGains<Scalar>& gains, const Model& model, Scalar period)
      : SampledExtendedEstimator(SampledIIEstimator<Scalar>(gains, period), model) {}
  /// With the drift observer of an estimator already made (its gains and period).
  SampledExtendedEstimator(const SampledIIEstimator<Scalar>& observer, const Model& model)
      : observer_(observer),
        model_((detail::require(model.validate(observer.period())), model)),
        period_(observer.period()),
        inverse_period_(1 / observer.period()),
        inverse_yaw_bias_speed_(1 / model.yaw_bias_speed),
        inverse_yaw_scale_rate_(1 / model.yaw_scale_rate),
        inverse_yaw_lag_acceleration_(1 / model.yaw_lag_acceleration),
        smoothing_(std::exp(-observer.period() / model.filter_time)),
        decoupled_(observer.axesDecoupled()) {
    const auto& phi = observer_.transition();
    const auto& g = observer_.inputGain();
    axes_ = {phi(0, 0), phi(0, 2), g(0, 0), phi(1, 1), phi(1, 3), g(1, 1),
             phi(2, 0), phi(2, 2), g(2, 0), phi(3, 1), phi(3, 3), g(3, 1)};
    pairable_ = !model_.speed_scale && decoupled_ && axes_[0] == axes_[3] && axes_[1] == axes_[4] &&
                axes_[2] == axes_[5] && axes_[6] == axes_[9] && axes_[7] == axes_[10] && axes_[8] == axes_[11];
    structured_ = pairable_;
  }

  const Model& model() const noexcept { return model_; }
  const SampledIIEstimator<Scalar>& driftObserver() const noexcept { return observer_; }

  void reset(const Vector& position, const Rotation& heading, const Vector& disturbance_prior = Vector::Zero(),
             const Vector& rate_prior = Vector::Zero()) {
    detail::requireFinite("position", position);
    detail::requireFinite("disturbance_prior", disturbance_prior);
    detail::requireFinite("rate_prior", rate_prior);
    state_ = Snapshot{};
    if (model_.drift) {  // fixed-size halves, as SampledIIEstimator::reset
      state_.xi.template head<2>() = disturbance_prior;
      state_.xi.template tail<2>() = rate_prior;
    }
    state_.position = position;
    state_.heading = heading;
    structured_ = pairable_;
  }

  /// The state after one period from finite inputs (the pose at its end, the command held over
  /// it), in `next`, without taking it; kOutOfRange when an estimate would leave the library's
  /// range. `hold`: the estimates stay, the pose re-anchors.
  UNICYCLE_HOT_INLINE Status propose(const Vector& position, const Rotation& heading, Scalar speed, Scalar yaw_rate,
                                     bool hold, Snapshot& next) const noexcept {
    if (hold) {
      next = state_;
      next.position = position;
      next.heading = heading;
      if (model_.lagEstimated()) next.last_speed = speed;
      next.last_yaw_rate = yaw_rate;  // as below: the yaw lag's ṙ reads it
      return Status::kOk;
    }
    // Every field of `next` is written once below but τ̂, which with both sources the yaw regression
    // writes and the translation refines; the lag's fields only when the lag is estimated.
    next.position = position;
    next.heading = heading;
    // In scalars throughout: a 2-vector built from two scalars and read back as one packet waits
    // for the store to reach memory (no forwarding from two stores to one load), and this chain
    // is the step's longest.
    const Scalar h = period_;
    // The turn made over the period, from the two measured headings.
    const MeasuredTurn turn = measuredTurn(state_.heading, heading);
    const Scalar turn_rate = turn.angle * inverse_period_;
    // f = ∫₀ʰ R_k exp(φ s/h) e1 ds = h R_k (along, across), and J f
    const Scalar c0 = state_.heading.cos(), s0 = state_.heading.sin();
    const Scalar fx = h * (c0 * turn.along - s0 * turn.across), fy = h * (s0 * turn.along + c0 * turn.across);
    // h w̄ = X_{k+1} − X_k − v f
    const Scalar dx = position.x() - state_.position.x() - speed * fx;
    const Scalar dy = position.y() - state_.position.y() - speed * fy;
    yawRegression(speed, yaw_rate, turn_rate, next);
    next.last_yaw_rate = yaw_rate;
    if (model_.lagEstimated())
      translational<true>(speed, fx, fy, dx, dy, next);
    else if (model_.body_slip || model_.speed_scale)
      translational<false>(speed, fx, fy, dx, dy, next);
    else {
      next.slip_output = state_.slip_output;
      next.slip_regressor = state_.slip_regressor;
      next.body_slip = state_.body_slip;
      next.omega = state_.omega;
    }
    if (model_.drift)
      propagate(state_.xi, dx, dy, next.xi);  // ξ ← Φ ξ + G h w̄
    else
      next.xi = state_.xi;
    return detail::allInRange<Scalar>({next.xi(0), next.xi(1), next.xi(2), next.xi(3), next.omega(0, 0),
                                       next.omega(1, 0), next.omega(2, 0), next.omega(3, 0), next.omega(0, 1),
                                       next.omega(1, 1), next.omega(2, 1), next.omega(3, 1), next.yaw_bias.x(),
                                       next.yaw_bias.y(), next.yaw_scale}) &&
                   (!model_.lagEstimated() || detail::allInRange<Scalar>({next.omega_lag(0), next.omega_lag(1),
                                                                          next.omega_lag(2), next.omega_lag(3)}))
               ? Status::kOk
               : Status::kOutOfRange;
  }

  UNICYCLE_HOT_INLINE void accept(const Snapshot& next) noexcept { state_ = next; }

  /// Takes the pose as the new start of a period, the estimates untouched (after a fault).
  void rebase(const Vector& position, const Rotation& heading) noexcept {
    state_.position = position;
    state_.heading = heading;
  }

  /// The estimates a state holds, for the tracker.
  UNICYCLE_HOT_INLINE Estimate estimate(const Snapshot& s) const noexcept {
    // δ̂_w = C (ξ⁰ − Ω ĉ), δ̂'_w = C' (ξ⁰ − Ω ĉ), in scalars: the state was just stored as such.
    Estimate e;
    const bool slip = (model_.body_slip || model_.speed_scale) && model_.drift;
    const Scalar cx = slip ? s.body_slip.x() : Scalar(0), cy = slip ? s.body_slip.y() : Scalar(0);
    e.drift = Vector(s.xi(0) - (s.omega(0, 0) * cx + s.omega(0, 1) * cy),
                     s.xi(1) - (s.omega(1, 0) * cx + s.omega(1, 1) * cy));
    e.drift_rate = Vector(s.xi(2) - (s.omega(2, 0) * cx + s.omega(2, 1) * cy),
                          s.xi(3) - (s.omega(3, 0) * cx + s.omega(3, 1) * cy));
    if (model_.lagEstimated() && model_.drift) {  // − Ω_τ τ̂
      const Scalar tau = s.actuator_lag;
      e.drift -= Vector(s.omega_lag(0) * tau, s.omega_lag(1) * tau);
      e.drift_rate -= Vector(s.omega_lag(2) * tau, s.omega_lag(3) * tau);
    }
    // with the speed scale the first parameter is k (of v R e1), not the forward slip c_x
    e.body_slip = model_.speed_scale ? Vector(Scalar(0), s.body_slip.y()) : s.body_slip;
    e.speed_scale = model_.speed_scale ? s.body_slip.x() : Scalar(0);
    e.yaw_bias = s.yaw_bias.x();
    e.yaw_bias_per_speed = s.yaw_bias.y();
    e.yaw_scale = s.yaw_scale;
    e.actuator_lag = model_.lagEstimated() ? s.actuator_lag : Scalar(0);
    return e;
  }
  Estimate estimate() const noexcept { return estimate(state_); }

  const Snapshot& snapshot() const noexcept { return state_; }
  void restore(const Snapshot& s) {
    detail::require(validate(s));
    state_ = s;
    structured_ = pairable_ && s.isStructured();
  }

  /// The first field of `s` that is not finite, or none.
  [[nodiscard]] static Problem validate(const Snapshot& s) noexcept { return s.validate(); }

  using MeasuredTurn = unicycle::MeasuredTurn<Scalar>;
  /// The turn from R_a to R_b with its arc integrals (measured_turn.hpp).
  UNICYCLE_HOT_INLINE static MeasuredTurn measuredTurn(const Rotation& a, const Rotation& b) noexcept {
    return unicycle::measuredTurn(a, b);
  }

 private:
  /// The yaw regression into `next` (docs/design-notes.md): ϑ = φ/h − r = b0 + b1 v + s r − τ ṙ,
  /// regressor q = (1, v/v_s, r/r_s, −ṙ/ṙ_s) with ṙ the command's change over h (the components
  /// switched off are zero), all through H; normalised gradient, ŝ projected onto |ŝ| ≤ s_max, τ̂
  /// onto [0, τ_max].
  UNICYCLE_HOT_INLINE void yawRegression(Scalar speed, Scalar yaw_rate, Scalar turn_rate,
                                         Snapshot& next) const noexcept {
    if (!model_.yawRegression()) {
      next.yaw_output = state_.yaw_output;
      next.yaw_regressor = state_.yaw_regressor;
      next.yaw_scale_regressor = state_.yaw_scale_regressor;
      next.yaw_bias = state_.yaw_bias;
      next.yaw_scale = state_.yaw_scale;
      next.yaw_lag_regressor = state_.yaw_lag_regressor;
      return;
    }
    const Scalar h = period_, a = smoothing_, b = 1 - smoothing_;
    const Scalar output = a * state_.yaw_output + b * (turn_rate - yaw_rate);
    const bool bias = model_.yaw_bias, scale = model_.yaw_scale, lag = model_.yaw_lag;
    const Scalar q0 = bias ? a * state_.yaw_regressor.x() + b : Scalar(0);
    const Scalar q1 = bias ? a * state_.yaw_regressor.y() + b * speed * inverse_yaw_bias_speed_ : Scalar(0);
    const Scalar q2 = scale ? a * state_.yaw_scale_regressor + b * yaw_rate * inverse_yaw_scale_rate_ : Scalar(0);
    const Scalar q3 = lag ? a * state_.yaw_lag_regressor -
                                b * (yaw_rate - state_.last_yaw_rate) * inverse_period_ * inverse_yaw_lag_acceleration_
                          : Scalar(0);
    const Scalar error = output - q0 * state_.yaw_bias.x() - q1 * state_.yaw_bias.y() * model_.yaw_bias_speed -
                         q2 * state_.yaw_scale * model_.yaw_scale_rate -
                         q3 * state_.actuator_lag * model_.yaw_lag_acceleration;
    const Scalar step = model_.yaw_bias_gain * h * error / (Scalar(0.01) + q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3);
    next.yaw_output = output;
    next.yaw_regressor = Vector(q0, q1);
    next.yaw_scale_regressor = q2;
    next.yaw_bias = Vector(state_.yaw_bias.x() + step * q0, state_.yaw_bias.y() + step * q1 * inverse_yaw_bias_speed_);
    next.yaw_scale =
        std::clamp(state_.yaw_scale + step * q2 * inverse_yaw_scale_rate_, -model_.max_yaw_scale, model_.max_yaw_scale);
    next.yaw_lag_regressor = q3;
    if (lag)  // translational<true> adds its step once τ̂ ≥ lag_evidence (with actuator_lag)
      next.actuator_lag = std::clamp(state_.actuator_lag + step * q3 * inverse_yaw_lag_acceleration_, Scalar(0),
                                     model_.max_actuator_lag);
  }

  /// The regression of the translation into `next` (docs/design-notes.md): the body slip c, and
  /// with kLag the lag τ as its third column (learned here with actuator_lag, with yaw_lag too
  /// once τ̂ ≥ lag_evidence; otherwise taken as known). Ψ = [[p, r], [q, t]] (J f = (−fy, fx)),
  /// the lag's column (lx, ly); Y = w̄ − C ξ⁰ = Ψ c + ε with Ψ = M − C Ω (the observer's Ω and ξ⁰
  /// before this period), both through H.
  template <bool kLag>
  UNICYCLE_HOT_INLINE void translational(Scalar speed, Scalar fx, Scalar fy, Scalar dx, Scalar dy,
                                         Snapshot& next) const noexcept {
    if constexpr (!kLag) {
      if (structured_ && model_.drift) return pairedSlip(speed, fx, fy, dx, dy, next);
    }
    const Scalar h = period_, a = smoothing_, b = 1 - smoothing_;
    const bool slip = model_.body_slip, scale = model_.speed_scale;
    // M = |v| [f, J f] / h, its first column v f / h for the speed scale; the lag's column
    // m_τ = −(Δv/h) f/h, Δv the command's change
    const Scalar m = slip ? std::abs(speed) * inverse_period_ : Scalar(0);
    const Scalar m0 = scale ? speed * inverse_period_ : m;
    Scalar p = m0 * fx, q = m0 * fy, r = -m * fy, t = m * fx;
    Scalar yx = dx * inverse_period_, yy = dy * inverse_period_;
    Scalar lx = 0, ly = 0;
    const Scalar change = kLag ? (speed - state_.last_speed) * inverse_period_ : Scalar(0);  // Δv/h
    if constexpr (kLag) {
      lx = -change * fx * inverse_period_;
      ly = -change * fy * inverse_period_;
    }
    if (model_.drift) {
      p -= state_.omega(0, 0);
      q -= state_.omega(1, 0);
      r -= state_.omega(0, 1);
      t -= state_.omega(1, 1);
      yx -= state_.xi(0);
      yy -= state_.xi(1);
      if constexpr (kLag) {
        lx -= state_.omega_lag(0);
        ly -= state_.omega_lag(1);
      }
    }
    const auto& z0 = state_.slip_regressor;
    p = a * z0(0, 0) + b * p;
    q = a * z0(1, 0) + b * q;
    r = a * z0(0, 1) + b * r;
    t = a * z0(1, 1) + b * t;
    yx = a * state_.slip_output.x() + b * yx;
    yy = a * state_.slip_output.y() + b * yy;
    const Scalar cx = state_.body_slip.x(), cy = state_.body_slip.y();
    Scalar ex = yx - (p * cx + r * cy), ey = yy - (q * cx + t * cy);  // Y_f − Ψ_f θ̂
    const Scalar floor = model_.body_slip_speed;
    Scalar norm = floor * floor + (p * p + q * q + r * r + t * t) / 2;
    const Scalar tau = state_.actuator_lag, weight = model_.actuator_lag_weight;  // Γ = diag(1, 1, w)
    [[maybe_unused]] const bool learns = model_.actuator_lag && (!model_.yaw_lag || tau >= model_.lag_evidence);
    if constexpr (kLag) {
      lx = a * state_.lag_regressor.x() + b * lx;
      ly = a * state_.lag_regressor.y() + b * ly;
      ex -= lx * tau;
      ey -= ly * tau;
      if (learns) norm += weight * (lx * lx + ly * ly);
    }
    const Scalar gain = model_.body_slip_gain * h / norm;
    next.slip_output = Vector(yx, yy);
    next.slip_regressor << p, r, q, t;
    if (slip || scale) {
      // ĉ + μ h Ψ_fᵀ e / n
      next.body_slip = slipInBall(cx + gain * (p * ex + q * ey), cy + gain * (r * ex + t * ey));
    } else {
      next.body_slip = state_.body_slip;
    }
    if constexpr (kLag) {
      next.last_speed = speed;
      next.lag_regressor = Vector(lx, ly);
      if (learns) {  // from the yaw regression's τ̂ when it has set one
        const Scalar base = model_.yaw_lag ? next.actuator_lag : tau;
        next.actuator_lag = std::clamp(base + weight * gain * (lx * ex + ly * ey), Scalar(0), model_.max_actuator_lag);
      }
    }
    propagateRegressors<kLag>(speed, fx, fy, change, next);
  }

  /// The observer's response to the regressors: Ω ← Φ Ω + G h M, h M = |v| [f, J f] (v f first
  /// for the speed scale); with kLag its third column takes h m_τ = −Δv f/h (`change` = Δv/h).
  template <bool kLag>
  UNICYCLE_HOT_INLINE void propagateRegressors(Scalar speed, Scalar fx, Scalar fy, Scalar change,
                                               Snapshot& next) const noexcept {
    const bool slip = model_.body_slip, scale = model_.speed_scale;
    if (model_.drift) {
      if (slip || scale) {
        const Scalar v = slip ? std::abs(speed) : Scalar(0), v0 = scale ? speed : v;
        propagate(state_.omega.col(0), v0 * fx, v0 * fy, next.omega.col(0));
        propagate(state_.omega.col(1), -v * fy, v * fx, next.omega.col(1));
      } else {
        next.omega = state_.omega;
      }
      if constexpr (kLag) propagate(state_.omega_lag, -change * fx, -change * fy, next.omega_lag);
    } else {
      next.omega = state_.omega;
      if constexpr (kLag) next.omega_lag = state_.omega_lag;
    }
  }

  /// translational<false> for a J-paired state (isStructured) with the drift observed: Ψ_f =
  /// [[p, −q], [q, p]] and Ω's second column J-paired with its first, so only p, q and the first
  /// column are updated (as one complex number ψ = p + i q: Ψ_f ĉ = ψ ĉ, Ψ_fᵀ e = conj(ψ) e,
  /// ½‖Ψ_f‖²_F = |ψ|²), the same values as the general form's.
  UNICYCLE_HOT_INLINE void pairedSlip(Scalar speed, Scalar fx, Scalar fy, Scalar dx, Scalar dy,
                                      Snapshot& next) const noexcept {
    const Scalar h = period_, a = smoothing_, b = 1 - smoothing_, inverse_h = inverse_period_;
    const Scalar v = std::abs(speed), m = v * inverse_h;
    const Scalar o0 = state_.omega(0, 0), o1 = state_.omega(1, 0), o2 = state_.omega(2, 0), o3 = state_.omega(3, 0);
    const Scalar x0 = state_.xi(0), x1 = state_.xi(1);
    const Scalar p = a * state_.slip_regressor(0, 0) + b * (m * fx - o0);
    const Scalar q = a * state_.slip_regressor(1, 0) + b * (m * fy - o1);
    const Scalar yx = a * state_.slip_output.x() + b * (dx * inverse_h - x0);
    const Scalar yy = a * state_.slip_output.y() + b * (dy * inverse_h - x1);
    const Scalar cx = state_.body_slip.x(), cy = state_.body_slip.y();
    const Scalar ex = yx - (p * cx - q * cy), ey = yy - (q * cx + p * cy);  // Y_f − ψ ĉ
    const Scalar floor = model_.body_slip_speed;
    const Scalar gain = model_.body_slip_gain * h / (floor * floor + (p * p + q * q));
    // Ω's first column ← Φ Ω + G h |v| f, the second J-paired with it
    const Scalar w0 = v * fx, w1 = v * fy;
    const Scalar n0 = axes_[0] * o0 + axes_[1] * o2 + axes_[2] * w0;
    const Scalar n1 = axes_[0] * o1 + axes_[1] * o3 + axes_[2] * w1;
    const Scalar n2 = axes_[6] * o0 + axes_[7] * o2 + axes_[8] * w0;
    const Scalar n3 = axes_[6] * o1 + axes_[7] * o3 + axes_[8] * w1;
    next.slip_output = Vector(yx, yy);
    next.slip_regressor << p, -q, q, p;
    next.body_slip = slipInBall(cx + gain * (p * ex + q * ey), cy + gain * (p * ey - q * ex));  // ĉ + μ h conj(ψ) e / n
    next.omega << n0, -n1, n1, n0, n2, -n3, n3, n2;
  }

  /// (nx, ny) projected onto the ball ‖c‖ ≤ c_max (max_body_slip), the slip's projection in both
  /// forms of its update; no square root unless it is outside.
  UNICYCLE_HOT_INLINE Vector slipInBall(Scalar nx, Scalar ny) const noexcept {
    const Scalar limit = model_.max_body_slip, size2 = nx * nx + ny * ny;
    if (size2 > limit * limit) {
      const Scalar shrink = limit / std::sqrt(size2);
      nx *= shrink;
      ny *= shrink;
    }
    return Vector(nx, ny);
  }

  /// The drift observer's Φ x + G w into `next`: with diagonal Γ1 and Γ2 (the paper's, and every
  /// isotropic gain) the axes do not couple, and each row takes its own axis only (three
  /// products instead of six; the products left out are exact zeros, so the value is the same up
  /// to the sign of a zero).
  template <class Column, class Destination>
  UNICYCLE_HOT_INLINE void propagate(const Column& x, Scalar wx, Scalar wy, Destination&& next) const noexcept {
    if (!decoupled_) return observer_.propagate(x, wx, wy, next);
    const Scalar x0 = x(0), x1 = x(1), x2 = x(2), x3 = x(3);
    const Scalar n0 = axes_[0] * x0 + axes_[1] * x2 + axes_[2] * wx;
    const Scalar n1 = axes_[3] * x1 + axes_[4] * x3 + axes_[5] * wy;
    const Scalar n2 = axes_[6] * x0 + axes_[7] * x2 + axes_[8] * wx;
    const Scalar n3 = axes_[9] * x1 + axes_[10] * x3 + axes_[11] * wy;
    next(0) = n0;
    next(1) = n1;
    next(2) = n2;
    next(3) = n3;
  }
  SampledIIEstimator<Scalar> observer_;  // Φ and G of the drift observer
  Model model_;
  Scalar period_;
  Scalar inverse_period_;                // 1/h
  Scalar inverse_yaw_bias_speed_;        // 1/v_s
  Scalar inverse_yaw_scale_rate_;        // 1/r_s
  Scalar inverse_yaw_lag_acceleration_;  // 1/ṙ_s
  Scalar smoothing_;                     // exp(−h/τ_f)
  bool decoupled_;                       // observer_.axesDecoupled(): propagate's short form applies
  std::array<Scalar, 12> axes_{};        // Φ and G's entries of each row's own axis, for propagate
  bool pairable_ = false;    // the slip's columns can stay J-paired: Φ alike on both axes, M = |v| [f, J f]
  bool structured_ = false;  // pairable_, and the state isStructured (pairedSlip applies)
  Snapshot state_;
};

using SampledExtendedEstimatord = SampledExtendedEstimator<double>;
using SampledExtendedEstimatorf = SampledExtendedEstimator<float>;

}  // namespace unicycle
