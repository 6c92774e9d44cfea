// Each operation of the library, paired in this binary with a flat hand-written loop of the
// same formulas (plain doubles, no classes, no Eigen). The ratio library/flat is the cost of
// the abstraction; run with --benchmark_repetitions to see the spread.
//
//   build/bench/benchmarks/unicycle_benchmarks --benchmark_min_time=0.2
#include "closed_loop.hpp"

#include <unicycle/unicycle.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

using namespace unicycle;

namespace flat {

// ---- SO(2) composition with the same Newton renormalisation --------------------------------
inline void compose(double& c, double& s, double c2, double s2) {
  const double cn = c * c2 - s * s2, sn = s * c2 + c * s2;
  const double k = (3.0 - (cn * cn + sn * sn)) * 0.5;
  c = k * cn;
  s = k * sn;
}

// ---- the tracker, eqs. (3), (8), (11) ----------------------------------------------------------
struct Gains {
  double kp00, kp01, kp11, kr;
};
struct Diagnostics {
  double cd, sd, tr, er, rd;
};
inline void tracker(const Gains& g, double x, double y, double c, double s, double xd, double yd, double vxd,
                    double vyd, double axd, double ayd, double dx, double dy, double drx, double dry, double& v,
                    double& r, Diagnostics& diag) {
  const double ex = x - xd, ey = y - yd;
  const double ux = -(g.kp00 * ex + g.kp01 * ey) - dx + vxd;
  const double uy = -(g.kp01 * ex + g.kp11 * ey) - dy + vyd;
  const double along = ux * c + uy * s, across = ux * s - uy * c;
  v = along;
  const double wx = v * c + dx - vxd, wy = v * s + dy - vyd;
  const double udx = -(g.kp00 * wx + g.kp01 * wy) - drx + axd;
  const double udy = -(g.kp01 * wx + g.kp11 * wy) - dry + ayd;
  const double n2 = ux * ux + uy * uy;
  const double inv = 1.0 / std::sqrt(n2);
  diag.cd = ux * inv;
  diag.sd = uy * inv;
  diag.tr = 2.0 * along * inv;
  diag.er = across * inv;
  diag.rd = (ux * udy - uy * udx) / n2;
  r = diag.rd - g.kr * along * across / (n2 + 4.0 * along * along);
}

// ---- the sampled estimator: exact arc, then ξ = Φ ξ + G (ΔX − D) ------------------------------
struct Estimator {
  double phi[16], gain[8], xi[4], px, py, pc, ps, h;
};
inline void estimatorUpdate(Estimator& e, double x, double y, double c, double s, double v, double r) {
  const double p = r * e.h;
  double along, across;
  if (std::abs(p) < 0.01) {
    const double p2 = p * p;
    along = e.h * (1.0 + p2 * (-1.0 / 6 + p2 * (1.0 / 120)));
    across = e.h * p * (0.5 + p2 * (-1.0 / 24 + p2 * (1.0 / 720)));
  } else if (std::abs(p) < 0.1) {
    const double p2 = p * p;
    along = e.h * (1.0 + p2 * (-1.0 / 6 + p2 * (1.0 / 120 + p2 * (-1.0 / 5040 + p2 * (1.0 / 362880)))));
    across = e.h * p * (0.5 + p2 * (-1.0 / 24 + p2 * (1.0 / 720 + p2 * (-1.0 / 40320 + p2 * (1.0 / 3628800)))));
  } else {
    along = std::sin(p) / r;
    across = (1.0 - std::cos(p)) / r;
  }
  const double mx = v * (e.pc * along - e.ps * across), my = v * (e.ps * along + e.pc * across);
  const double wx = x - e.px - mx, wy = y - e.py - my;
  double next[4];
  for (int i = 0; i < 4; ++i)
    next[i] = e.phi[4 * i] * e.xi[0] + e.phi[4 * i + 1] * e.xi[1] + e.phi[4 * i + 2] * e.xi[2] +
              e.phi[4 * i + 3] * e.xi[3] + e.gain[2 * i] * wx + e.gain[2 * i + 1] * wy;
  for (int i = 0; i < 4; ++i) e.xi[i] = next[i];
  e.px = x;
  e.py = y;
  e.pc = c;
  e.ps = s;
}

// ---- magnitude limits by one factor ------------------------------------------------------------
inline void limit(double vmax, double rmax, double& v, double& r) {
  double k = 1.0;
  if (std::abs(v) > vmax) k = std::min(k, vmax / std::abs(v));
  if (std::abs(r) > rmax) k = std::min(k, rmax / std::abs(r));
  v *= k;
  r *= k;
}

// ---- one RK4 step of the continuous closed loop on a straight reference ---------------------
struct Loop {
  Gains g;
  double g1, g2, slip;
};
inline void rhs(const Loop& L, double t, const double* z, double* dz) {
  // z = (x, y, θ, η1x, η1y, η2x, η2y); reference X_d = (0.15 t, 0)
  const double c = std::cos(z[2]), s = std::sin(z[2]);
  const double dx = z[3] + L.g1 * z[0], dy = z[4] + L.g1 * z[1];
  const double rx = z[5] + L.g2 * z[0], ry = z[6] + L.g2 * z[1];
  double v, r;
  Diagnostics diag;
  tracker(L.g, z[0], z[1], c, s, 0.15 * t, 0.0, 0.15, 0.0, 0.0, 0.0, dx, dy, rx, ry, v, r, diag);
  benchmark::DoNotOptimize(diag);
  const double vx = v * c, vy = v * s, a = std::abs(v) * L.slip;
  dz[0] = vx - a * s;
  dz[1] = vy + a * c;
  dz[2] = r;
  const double px = vx + dx, py = vy + dy;
  dz[3] = rx - L.g1 * px;
  dz[4] = ry - L.g1 * py;
  dz[5] = -L.g2 * px;
  dz[6] = -L.g2 * py;
}
inline void rk4(const Loop& L, double t, double h, double* z) {
  double k1[7], k2[7], k3[7], k4[7], w[7];
  rhs(L, t, z, k1);
  for (int i = 0; i < 7; ++i) w[i] = z[i] + 0.5 * h * k1[i];
  rhs(L, t + 0.5 * h, w, k2);
  for (int i = 0; i < 7; ++i) w[i] = z[i] + 0.5 * h * k2[i];
  rhs(L, t + 0.5 * h, w, k3);
  for (int i = 0; i < 7; ++i) w[i] = z[i] + h * k3[i];
  rhs(L, t + h, w, k4);
  for (int i = 0; i < 7; ++i) z[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

// ---- a robot's closed loop: the Controller's period, then the plant held over it -------------
// The same work as closed_loop.hpp's library loop, written out: the time and input checks, the
// circle's state at t, the estimator update with the command held over the last period, the stop
// test, the law with its range checks, the magnitude limits, and the plant's exact step with the
// paper's slip (arc by its series, heading by the group's increment).
struct Robot {
  double x, y, c, s;
};
inline bool inRange(double q) { return std::abs(q) <= 1e9; }
inline void arc(double r, double h, double& along, double& across) {
  const double p = r * h;
  if (std::abs(p) < 0.01) {
    const double p2 = p * p;
    along = h * (1.0 + p2 * (-1.0 / 6 + p2 * (1.0 / 120)));
    across = h * p * (0.5 + p2 * (-1.0 / 24 + p2 * (1.0 / 720)));
  } else if (std::abs(p) < 0.1) {
    const double p2 = p * p;
    along = h * (1.0 + p2 * (-1.0 / 6 + p2 * (1.0 / 120 + p2 * (-1.0 / 5040 + p2 * (1.0 / 362880)))));
    across = h * p * (0.5 + p2 * (-1.0 / 24 + p2 * (1.0 / 720 + p2 * (-1.0 / 40320 + p2 * (1.0 / 3628800)))));
  } else {
    along = std::sin(p) / r;
    across = (1.0 - std::cos(p)) / r;
  }
}
inline void turn(double& c, double& s, double w) {
  double cw, sw;
  if (std::abs(w) < 0.01) {
    const double w2 = w * w;
    cw = 1.0 + w2 * (-0.5 + w2 * (1.0 / 24 + w2 * (-1.0 / 720)));
    sw = w * (1.0 + w2 * (-1.0 / 6 + w2 * (1.0 / 120 + w2 * (-1.0 / 5040))));
  } else {
    cw = std::cos(w);
    sw = std::sin(w);
  }
  compose(c, s, cw, sw);
}
struct Loop2 {
  Gains g;
  Estimator e;
  double vmax, rmax, h, slip;
  double v = 0, r = 0, last_t = -1e300, held_c = 1, held_s = 0;
  bool stopped = false;
};
// One period; false on a fault (not reached here: the inputs stay in range).
inline bool period(Loop2& L, double t, Robot& robot) {
  if (!std::isfinite(t) || !(t > L.last_t)) return false;
  // the circle X_d = (cos ωt, sin ωt), ω = 0.15
  const double a = 0.15 * t, ca = std::cos(a), sa = std::sin(a);
  const double xd = ca, yd = sa, vxd = -0.15 * sa, vyd = 0.15 * ca, axd = -0.0225 * ca, ayd = -0.0225 * sa;
  double finite = 0;
  for (double q : {robot.x, robot.y, robot.c, robot.s, xd, yd, vxd, vyd, axd, ayd}) finite += q * 0.0;
  const double n2 = robot.c * robot.c + robot.s * robot.s;
  if (finite != 0.0 || n2 < 0.998001 || n2 > 1.002001) return false;
  for (double q : {robot.x, robot.y, xd, yd, vxd, vyd, axd, ayd})
    if (!inRange(q)) return false;
  // the estimator, with the command held over the period that ended
  const double saved[4] = {L.e.xi[0], L.e.xi[1], L.e.xi[2], L.e.xi[3]};
  estimatorUpdate(L.e, robot.x, robot.y, robot.c, robot.s, L.v, L.r);
  for (double q : L.e.xi)
    if (!inRange(q)) return false;
  const double ex = robot.x - xd, ey = robot.y - yd;
  const bool stopped = vxd * vxd + vyd * vyd < 1e-4 && ex * ex + ey * ey <= (L.stopped ? 1e-2 : 2.5e-3);
  double v, r;
  Diagnostics diag;
  tracker(L.g, robot.x, robot.y, robot.c, robot.s, xd, yd, vxd, vyd, axd, ayd, L.e.xi[0], L.e.xi[1], L.e.xi[2],
          L.e.xi[3], v, r, diag);
  if (!inRange(v) || !inRange(r) || !inRange(diag.rd) || !inRange(diag.tr) || !inRange(diag.er)) {
    for (int i = 0; i < 4; ++i) L.e.xi[i] = saved[i];
    return false;
  }
  limit(L.vmax, L.rmax, v, r);
  L.stopped = stopped;
  L.held_c = diag.cd;
  L.held_s = diag.sd;
  L.v = v;
  L.r = r;
  L.last_t = t;
  return true;
}
inline void plantStep(const Loop2& L, Robot& robot) {
  double along, across;
  arc(L.r, L.h, along, across);
  const double fx = robot.c * along - robot.s * across, fy = robot.s * along + robot.c * across;
  const double lx = -robot.c * across - robot.s * along, ly = -robot.s * across + robot.c * along;
  const double a = std::abs(L.v) * L.slip;
  robot.x += L.v * fx + a * lx;
  robot.y += L.v * fy + a * ly;
  turn(robot.c, robot.s, L.r * L.h);
}

}  // namespace flat

// The flat estimator's matrices, taken from the library's (Φ) or made up (G: any values do).
static flat::Estimator flatEstimator() {
  const SampledIIEstimatord lib(EstimatorGainsd::paper(), 0.01);
  flat::Estimator e{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) e.phi[4 * i + j] = lib.transition()(i, j);
  for (int i = 0; i < 8; ++i) e.gain[i] = 0.01 * (i + 1);
  e.h = 0.01;
  e.pc = std::cos(0.3);
  e.ps = std::sin(0.3);
  return e;
}

// The inputs move a little every iteration so that nothing is hoisted out of the loop.
static void SO2Compose_Library(benchmark::State& state) {
  SO2d r(0.1);
  const SO2d step(1e-3);
  for (auto _ : state) {
    r = r * step;
    benchmark::DoNotOptimize(r);
  }
}
static void SO2Compose_Flat(benchmark::State& state) {
  double c = std::cos(0.1), s = std::sin(0.1);
  const double c2 = std::cos(1e-3), s2 = std::sin(1e-3);
  for (auto _ : state) {
    flat::compose(c, s, c2, s2);
    benchmark::DoNotOptimize(c);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(SO2Compose_Library);
BENCHMARK(SO2Compose_Flat);

static void Tracker_Library(benchmark::State& state) {
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  ReferenceState<double> ref{{1.0, 0.5}, {0.15, 0.02}, {0.0, 0.001}};
  Eigen::Vector2d x(0.9, 0.4), d(0.01, -0.02), dr(0.001, 0.0);
  double theta = 0.3;
  for (auto _ : state) {
    const auto out = tracker.compute(x, SO2d::fromCosSinUnchecked(std::cos(theta), std::sin(theta)), ref, d, dr);
    theta += 1e-9 * out.yaw_rate;
    x.x() += 1e-12 * out.speed;
    benchmark::DoNotOptimize(out);
  }
}
static void Tracker_Flat(benchmark::State& state) {
  const flat::Gains g{0.7, 0.0, 0.7, 2.5};
  double x = 0.9, theta = 0.3, v, r;
  flat::Diagnostics diag;
  for (auto _ : state) {
    flat::tracker(g, x, 0.4, std::cos(theta), std::sin(theta), 1.0, 0.5, 0.15, 0.02, 0.0, 0.001, 0.01, -0.02, 0.001,
                  0.0, v, r, diag);
    benchmark::DoNotOptimize(diag);
    theta += 1e-9 * r;
    x += 1e-12 * v;
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(Tracker_Library);
BENCHMARK(Tracker_Flat);

static void EstimatorUpdate_Library(benchmark::State& state) {
  SampledIIEstimatord e(EstimatorGainsd::paper(), 0.01);
  e.reset({0.0, 0.0}, SO2d(0.3));
  Eigen::Vector2d x(0.0, 0.0);
  const SO2d heading(0.3);
  for (auto _ : state) {
    x.x() += 1.5e-3;
    e.update(x, heading, 0.15, 0.05);
    benchmark::DoNotOptimize(e.estimate());
  }
}
static void EstimatorUpdate_Flat(benchmark::State& state) {
  const SampledIIEstimatord lib(EstimatorGainsd::paper(), 0.01);
  flat::Estimator e{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) e.phi[4 * i + j] = lib.transition()(i, j);
  // G = Ψ L / h, recovered from the library's response to a unit residual.
  for (int j = 0; j < 2; ++j) {
    SampledIIEstimatord probe(EstimatorGainsd::paper(), 0.01);
    probe.reset({0.0, 0.0}, SO2d(0.0));
    probe.update(Eigen::Vector2d(j == 0, j == 1), SO2d(0.0), 0.0, 0.0);
    for (int i = 0; i < 4; ++i) e.gain[2 * i + j] = probe.estimate()(i);
  }
  e.h = 0.01;
  e.pc = std::cos(0.3);
  e.ps = std::sin(0.3);
  double x = 0.0;
  const double c = std::cos(0.3), s = std::sin(0.3);
  for (auto _ : state) {
    x += 1.5e-3;
    flat::estimatorUpdate(e, x, 0.0, c, s, 0.15, 0.05);
    benchmark::DoNotOptimize(e.xi);
  }
}
BENCHMARK(EstimatorUpdate_Library);
BENCHMARK(EstimatorUpdate_Flat);

// The estimator of the disturbances beyond the paper's (drift, body slip, yaw bias) alone, one
// period of propose and accept on a robot that drives and turns: against EstimatorUpdate_Library.
static void ExtendedEstimatorUpdate(benchmark::State& state) {
  SampledExtendedEstimatord e(EstimatorGainsd::paper(), EstimatorModeld::extended(), 0.01);
  Eigen::Vector2d x(0.0, 0.0);
  SO2d heading(0.3);
  const SO2d turn(0.005);
  e.reset(x, heading);
  SampledExtendedEstimatord::Snapshot next;
  for (auto _ : state) {
    x += 1.5e-3 * heading.forward();
    heading = heading * turn;
    if (e.propose(x, heading, 0.15, 0.5, false, next) == Status::kOk) e.accept(next);
    benchmark::DoNotOptimize(e.snapshot());
  }
}
BENCHMARK(ExtendedEstimatorUpdate);

// Tracker and estimator together: what one control period costs before limits and checks.
static void TrackerPlusEstimator_Library(benchmark::State& state) {
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  SampledIIEstimatord e(EstimatorGainsd::paper(), 0.01);
  e.reset({0.0, 0.0}, SO2d(0.3));
  ReferenceState<double> ref{{1.0, 0.5}, {0.15, 0.02}, {0.0, 0.001}};
  Eigen::Vector2d x(0.9, 0.4);
  SO2d heading(0.3);
  double v = 0.15, r = 0.0;
  for (auto _ : state) {
    x.x() += 1e-6;
    e.update(x, heading, v, r);
    const auto out = tracker.compute(x, heading, ref, e.disturbance(), e.disturbanceRate());
    v = out.speed;
    r = out.yaw_rate;
    benchmark::DoNotOptimize(r);
  }
}
static void TrackerPlusEstimator_Flat(benchmark::State& state) {
  flat::Estimator e = flatEstimator();
  const flat::Gains g{0.7, 0.0, 0.7, 2.5};
  const double c = std::cos(0.3), s = std::sin(0.3);
  double x = 0.9, v = 0.15, r = 0.0;
  flat::Diagnostics diag;
  for (auto _ : state) {
    x += 1e-6;
    flat::estimatorUpdate(e, x, 0.4, c, s, v, r);
    flat::tracker(g, x, 0.4, c, s, 1.0, 0.5, 0.15, 0.02, 0.0, 0.001, e.xi[0], e.xi[1], e.xi[2], e.xi[3], v, r, diag);
    benchmark::DoNotOptimize(diag);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(TrackerPlusEstimator_Library);
BENCHMARK(TrackerPlusEstimator_Flat);

// One period of the real-time Controller: checks, estimator, tracker, limits, delay line.
static void ControllerStep_Library(benchmark::State& state) {
  ControllerConfigd config = ControllerConfigd::paper();  // the flat loop's law
  config.limits.max_speed = 0.25;
  config.limits.max_yaw_rate = 0.8;
  Controllerd controller(config);
  controller.reset({0.0, 0.0}, SO2d(0.3));
  const ReferenceState<double> ref{{1.0, 0.5}, {0.15, 0.02}, {0.0, 0.001}};
  Eigen::Vector2d x(0.9, 0.4);
  const SO2d heading(0.3);
  for (auto _ : state) {
    x.x() += 1e-6;
    const auto out = controller.step(x, heading, ref);
    benchmark::DoNotOptimize(out.command);
  }
}
static void ControllerStep_Flat(benchmark::State& state) {
  flat::Estimator e = flatEstimator();
  const flat::Gains g{0.7, 0.0, 0.7, 2.5};
  const double c = std::cos(0.3), s = std::sin(0.3);
  double x = 0.9, v = 0.0, r = 0.0, held_c = c, held_s = s;
  bool stopped = false;
  flat::Diagnostics diag;
  for (auto _ : state) {
    x += 1e-6;
    // the same steps as Controller::step: input checks, rotation check, estimator, stop logic,
    // tracker, magnitude limits, memory of the command sent
    double sum = 0;
    for (double q : {x, 0.4, c, s, 1.0, 0.5, 0.15, 0.02, 0.0, 0.001}) sum += q * 0.0;
    const double n2 = c * c + s * s;
    if (sum != 0.0 || n2 < 0.998001 || n2 > 1.002001) {
      v = r = 0.0;
      continue;
    }
    flat::estimatorUpdate(e, x, 0.4, c, s, v, r);
    const double ex = x - 1.0, ey = 0.4 - 0.5;
    stopped = 0.15 * 0.15 + 0.02 * 0.02 < 1e-4 && ex * ex + ey * ey <= (stopped ? 1e-2 : 2.5e-3);
    flat::tracker(g, x, 0.4, c, s, 1.0, 0.5, 0.15, 0.02, 0.0, 0.001, e.xi[0], e.xi[1], e.xi[2], e.xi[3], v, r, diag);
    if (!stopped) {
      held_c = diag.cd;
      held_s = diag.sd;
    }
    benchmark::DoNotOptimize(diag);
    flat::limit(0.25, 0.8, v, r);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(held_c);
    benchmark::DoNotOptimize(held_s);
  }
}
BENCHMARK(ControllerStep_Library);
BENCHMARK(ControllerStep_Flat);

// Many robots per call: one ControllerBank step of 1000 robots against 1000 Controller steps
// (the "flat" side here is the single-robot library call, N times: the bank's own overhead).
constexpr std::size_t kRobots = 1000;
static void ControllerBankStep1000_Library(benchmark::State& state) {
  ControllerBankd bank(ControllerConfigd(), kRobots);
  const Referenced reference(references::square<double>());
  std::vector<Eigen::Vector2d> x(kRobots, Eigen::Vector2d(0.1, 0.0));
  std::vector<double> th(kRobots, 0.3);
  std::vector<Commandd> commands(kRobots);
  std::vector<Status> statuses(kRobots);
  double t = 0;
  for (auto _ : state) {
    t += 0.01;
    bank.step(t, x.data(), th.data(), reference, commands.data(), statuses.data());
    benchmark::DoNotOptimize(commands.data());
  }
}
static void ControllerBankStep1000_Flat(benchmark::State& state) {
  std::vector<Controllerd> controllers(kRobots, Controllerd(ControllerConfigd()));
  const Referenced reference(references::square<double>());
  std::vector<Eigen::Vector2d> x(kRobots, Eigen::Vector2d(0.1, 0.0));
  std::vector<double> th(kRobots, 0.3);
  std::vector<Commandd> commands(kRobots);
  double t = 0;
  for (auto _ : state) {
    t += 0.01;
    for (std::size_t i = 0; i < kRobots; ++i)
      commands[i] = controllers[i].step(t, x[i], SO2d(th[i]), reference).command;
    benchmark::DoNotOptimize(commands.data());
  }
}
BENCHMARK(ControllerBankStep1000_Library);
BENCHMARK(ControllerBankStep1000_Flat);

// One RK4 step of the paper's continuous closed loop (four evaluations of the whole loop).
static void ClosedLoopRk4Step_Library(benchmark::State& state) {
  SimulationConfigd config;
  config.disturbance = Disturbanced::paper();
  const ClosedLoopSimulationd sim(config);
  const auto reference = references::line<double>({0.0, 0.0}, {0.15, 0.0}, 1e9);
  auto s = sim.initialState();
  double t = 0.0;
  for (auto _ : state) {
    s = sim.step(t, 0.01, s, reference);
    t += 0.01;
    benchmark::DoNotOptimize(s);
  }
}
static void ClosedLoopRk4Step_Flat(benchmark::State& state) {
  const flat::Loop loop{{0.7, 0.0, 0.7, 2.5}, 0.5, 0.0625, 0.1};
  double z[7] = {0, 0, 0, 0, 0, 0, 0};
  double t = 0.0;
  for (auto _ : state) {
    flat::rk4(loop, t, 0.01, z);
    t += 0.01;
    benchmark::DoNotOptimize(z);
  }
}
BENCHMARK(ClosedLoopRk4Step_Library);
BENCHMARK(ClosedLoopRk4Step_Flat);

// A robot's closed loop (closed_loop.hpp): the controller on a moving reference and heading, then
// the plant. _Library goes through the compiled library (extern templates), _HeaderOnly (in
// bench_header_only.cpp) instantiates the headers itself; Step returns the full ControlOutput,
// Command the lean StepResult.
static void ClosedLoopStep_Library(benchmark::State& state) { closed_loop::runStep(state); }
static void ClosedLoopCommand_Library(benchmark::State& state) { closed_loop::runCommand(state); }
static void ClosedLoopCommandExtended_Library(benchmark::State& state) { closed_loop::runCommandExtended(state); }
static void ClosedLoopCommandDefault_Library(benchmark::State& state) { closed_loop::runCommandDefault(state); }
static void ClosedLoopCommandPredicted_Library(benchmark::State& state) { closed_loop::runCommandPredicted(state); }
static void ClosedLoop_Flat(benchmark::State& state) {
  const SampledIIEstimatord lib(EstimatorGainsd::paper(), closed_loop::kPeriod);
  flat::Loop2 loop{{0.7, 0.0, 0.7, 2.5}, {}, 0.5, 2.0, closed_loop::kPeriod, 0.1};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) loop.e.phi[4 * i + j] = lib.transition()(i, j);
    for (int j = 0; j < 2; ++j) loop.e.gain[2 * i + j] = lib.inputGain()(i, j);
  }
  const auto start = closed_loop::start();
  flat::Robot robot{start.position.x(), start.position.y(), start.heading.cos(), start.heading.sin()};
  loop.e.h = closed_loop::kPeriod;
  loop.e.px = robot.x;
  loop.e.py = robot.y;
  loop.e.pc = robot.c;
  loop.e.ps = robot.s;
  double t = 0;
  for (auto _ : state) {
    t += closed_loop::kPeriod;
    if (!flat::period(loop, t, robot)) loop.v = loop.r = 0;
    flat::plantStep(loop, robot);
    benchmark::DoNotOptimize(robot);
  }
}
BENCHMARK(ClosedLoopStep_Library);
BENCHMARK(ClosedLoopCommand_Library);
BENCHMARK(ClosedLoopCommandExtended_Library);
BENCHMARK(ClosedLoopCommandDefault_Library);
BENCHMARK(ClosedLoopCommandPredicted_Library);
BENCHMARK(ClosedLoop_Flat);

BENCHMARK_MAIN();
