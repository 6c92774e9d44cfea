// Built against the installed package: checks one step of the law against its closed form.
#include <unicycle/unicycle.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace unicycle;
  const GeometricTrackerd tracker(TrackerGainsd::paper());
  ReferenceState<double> reference;
  reference.velocity = Eigen::Vector2d(1.0, 0.0);
  // At X = X_d with no estimate, u = Ẋ_d = (1, 0): v = cos θ and e_R = sin θ.
  const double theta = 0.3;
  const auto out = tracker.compute(Eigen::Vector2d::Zero(), SO2d(theta), reference, Eigen::Vector2d::Zero(),
                                   Eigen::Vector2d::Zero());
  const bool ok = out.status == Status::kOk && std::abs(out.speed - std::cos(theta)) < 1e-15 &&
                  std::abs(out.attitude_error - std::sin(theta)) < 1e-15;
  std::printf("unicycle %s consumed: v = %.15f, e_R = %.15f: %s\n", kVersion, out.speed, out.attitude_error,
              ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
