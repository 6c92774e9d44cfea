// Explicit instantiations for float and double live in the compiled library (src/). Code that
// links unicycle::unicycle sees these declarations and does not instantiate the classes again;
// code that uses the headers alone (unicycle::headers) instantiates them itself.
#pragma once

#include "unicycle/baselines.hpp"
#include "unicycle/batch.hpp"
#include "unicycle/controller.hpp"
#include "unicycle/controller_bank.hpp"
#include "unicycle/estimator.hpp"
#include "unicycle/extended_estimator.hpp"
#include "unicycle/limits.hpp"
#include "unicycle/ltv.hpp"
#include "unicycle/plant.hpp"
#include "unicycle/reference.hpp"
#include "unicycle/sampled_simulation.hpp"
#include "unicycle/simulation.hpp"
#include "unicycle/so2.hpp"
#include "unicycle/tracker.hpp"
#include "unicycle/trajectory.hpp"

#define UNICYCLE_INSTANTIATE_CLASSES(PREFIX, S)                \
  PREFIX template class unicycle::SO2<S>;                      \
  PREFIX template struct unicycle::EstimatorGains<S>;          \
  PREFIX template class unicycle::IIEstimator<S>;              \
  PREFIX template class unicycle::SampledIIEstimator<S>;       \
  PREFIX template class unicycle::SampledExtendedEstimator<S>; \
  PREFIX template struct unicycle::TrackerGains<S>;            \
  PREFIX template class unicycle::GeometricTracker<S>;         \
  PREFIX template struct unicycle::Disturbance<S>;             \
  PREFIX template struct unicycle::ActuatorErrors<S>;          \
  PREFIX template struct unicycle::EstimatorModel<S>;          \
  PREFIX template struct unicycle::DisturbanceEstimate<S>;     \
  PREFIX template class unicycle::Unicycle<S>;                 \
  PREFIX template class unicycle::PiecewisePolynomial<S>;      \
  PREFIX template class unicycle::Circle<S>;                   \
  PREFIX template class unicycle::Reference<S>;                \
  PREFIX template struct unicycle::SimulationConfig<S>;        \
  PREFIX template struct unicycle::SimulationLog<S>;           \
  PREFIX template class unicycle::ClosedLoopSimulation<S>;     \
  PREFIX template class unicycle::CommandLimiter<S>;           \
  PREFIX template class unicycle::YawRateFilter<S>;            \
  PREFIX template struct unicycle::CommandLimits<S>;           \
  PREFIX template struct unicycle::ControllerConfig<S>;        \
  PREFIX template class unicycle::Controller<S>;               \
  PREFIX template struct unicycle::SampledSimulationConfig<S>; \
  PREFIX template struct unicycle::SampledLog<S>;              \
  PREFIX template class unicycle::SampledSimulation<S>;        \
  PREFIX template struct unicycle::TrajectoryConstraints<S>;   \
  PREFIX template class unicycle::QuinticPath<S>;              \
  PREFIX template class unicycle::Trajectory<S>;               \
  PREFIX template class unicycle::TurnInPlace<S>;              \
  PREFIX template class unicycle::Route<S>;                    \
  PREFIX template class unicycle::LtvUnicycleTracker<S>;

#define UNICYCLE_INSTANTIATE_RUN(PREFIX, S, REF)                                                            \
  PREFIX template bool unicycle::ClosedLoopSimulation<S>::run<REF>(const REF&, unicycle::SimulationLog<S>&, \
                                                                   unicycle::RunControl*) const;

#define UNICYCLE_INSTANTIATE_SAMPLED(PREFIX, S, REF)                                                  \
  PREFIX template bool unicycle::SampledSimulation<S>::run<REF>(const REF&, unicycle::SampledLog<S>&, \
                                                                unicycle::RunControl*) const;

#define UNICYCLE_INSTANTIATE_BATCH(PREFIX, S, REF)                                                            \
  PREFIX template unicycle::BatchResult<S> unicycle::runBatch<S, REF>(                                        \
      const std::vector<unicycle::SampledSimulationConfig<S>>&, const REF&, const unicycle::BatchOptions<S>&, \
      unicycle::RunControl*);

#define UNICYCLE_INSTANTIATE_BANK(PREFIX, S, REF)                                                                    \
  PREFIX template void unicycle::ControllerBank<S>::step<REF>(unicycle::Time, const unicycle::Vector2<S>*, const S*, \
                                                              const REF&, unicycle::Command<S>*,                     \
                                                              unicycle::Status*) noexcept;

// The LTV controller's Riccati solve (riccati.hpp) at its size: three states, two inputs.
#define UNICYCLE_INSTANTIATE_RICCATI(PREFIX, S)                                                    \
  PREFIX template Eigen::Matrix<S, 3, 3> unicycle::solveDare<S, 3, 2>(                             \
      const Eigen::Matrix<S, 3, 3>&, const Eigen::Matrix<S, 3, 2>&, const Eigen::Matrix<S, 3, 3>&, \
      const Eigen::Matrix<S, 2, 2>&);                                                              \
  PREFIX template Eigen::Matrix<S, 2, 3> unicycle::lqrGain<S, 3, 2>(                               \
      const Eigen::Matrix<S, 3, 3>&, const Eigen::Matrix<S, 3, 2>&, const Eigen::Matrix<S, 3, 3>&, \
      const Eigen::Matrix<S, 2, 2>&);

// The classes, and the member templates that run a reference (simulations, batches, banks):
// two halves, so that a parallel build compiles each scalar's instantiations on two cores.
#define UNICYCLE_INSTANTIATE_TYPES(PREFIX, S) \
  UNICYCLE_INSTANTIATE_CLASSES(PREFIX, S)     \
  UNICYCLE_INSTANTIATE_RICCATI(PREFIX, S)

#define UNICYCLE_INSTANTIATE_RUNS(PREFIX, S)                                \
  UNICYCLE_INSTANTIATE_SAMPLED(PREFIX, S, unicycle::Reference<S>)           \
  UNICYCLE_INSTANTIATE_SAMPLED(PREFIX, S, unicycle::PiecewisePolynomial<S>) \
  UNICYCLE_INSTANTIATE_SAMPLED(PREFIX, S, unicycle::Circle<S>)              \
  UNICYCLE_INSTANTIATE_BATCH(PREFIX, S, unicycle::Reference<S>)             \
  UNICYCLE_INSTANTIATE_BATCH(PREFIX, S, unicycle::PiecewisePolynomial<S>)   \
  UNICYCLE_INSTANTIATE_BATCH(PREFIX, S, unicycle::Circle<S>)                \
  UNICYCLE_INSTANTIATE_RUN(PREFIX, S, unicycle::Reference<S>)               \
  UNICYCLE_INSTANTIATE_RUN(PREFIX, S, unicycle::PiecewisePolynomial<S>)     \
  UNICYCLE_INSTANTIATE_RUN(PREFIX, S, unicycle::Circle<S>)                  \
  UNICYCLE_INSTANTIATE_BANK(PREFIX, S, unicycle::Reference<S>)

#define UNICYCLE_INSTANTIATE_ALL(PREFIX, S) \
  UNICYCLE_INSTANTIATE_TYPES(PREFIX, S)     \
  UNICYCLE_INSTANTIATE_RUNS(PREFIX, S)

#if defined(UNICYCLE_EXTERN_TEMPLATES)
UNICYCLE_INSTANTIATE_ALL(extern, double)
// A library built for double alone (the sanitizer build of the test command) leaves float to
// be instantiated where it is used.
#if !defined(UNICYCLE_LIBRARY_DOUBLE_ONLY)
UNICYCLE_INSTANTIATE_ALL(extern, float)
#endif
#endif
