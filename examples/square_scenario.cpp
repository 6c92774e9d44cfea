// The paper's square (Table 1) with its gains, initial state and slip, end to end in C++.
#include <unicycle/unicycle.hpp>

#include <cstdio>

int main() {
  using namespace unicycle;
  const auto reference = references::square<double>();
  const ClosedLoopSimulationd simulation(SimulationConfigd::paper(120.0));
  const SimulationLog<double> log = simulation.run(reference);

  // Errors over the last 10 s of each 30 s side, after the transient of its corner.
  std::printf("unicycle %s: the paper's square, %ld steps of at most %.3g s\n", kVersion,
              static_cast<long>(log.size() - 1), simulation.config().step);
  std::printf("%-8s %16s %16s %18s\n", "side", "max |X - X_d| [m]", "max |e_R|", "max |d - d^| [m/s]");
  for (int side = 0; side < 4; ++side) {
    double position = 0, attitude = 0, estimate = 0;
    for (Eigen::Index k = 0; k < log.size(); ++k) {
      const double t = log.time(k);
      if (t < 30.0 * side + 20.0 || t >= 30.0 * (side + 1)) continue;  // the corner itself belongs to the next side
      position = std::max(position, (log.position.row(k) - log.reference.row(k)).norm());
      attitude = std::max(attitude, std::abs(log.attitude_error(k)));
      estimate = std::max(estimate, (log.disturbance.row(k) - log.estimate.row(k)).norm());
    }
    std::printf("%-8d %16.3e %16.3e %18.3e\n", side + 1, position, attitude, estimate);
  }
  const Eigen::Index last = log.size() - 1;
  std::printf("final: |X - X_d| = %.3e m, e_R = %.3e, |d - d^| = %.3e m/s\n",
              (log.position.row(last) - log.reference.row(last)).norm(), log.attitude_error(last),
              (log.disturbance.row(last) - log.estimate.row(last)).norm());
  return 0;
}
