// Every configuration's validate() returns its first problem (the field, the requirement, the
// bound and the value) without throwing, and the constructors raise exactly that problem.
#include "support.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace unicycle::test {
namespace {

static_assert(noexcept(std::declval<const ControllerConfigd&>().validate()), "validate() never throws");
static_assert(noexcept(std::declval<const SampledSimulationConfigd&>().validate()), "validate() never throws");

TEST(Problem, EveryDefaultConfigurationIsValid) {
  EXPECT_FALSE(ControllerConfigd().validate());
  EXPECT_FALSE(ControllerConfigd::paper().validate());
  EXPECT_FALSE(ControllerConfigf().validate());
  EXPECT_FALSE(TrackerGainsd::paper().validate());
  EXPECT_FALSE(EstimatorGainsd::paper().validate());
  EXPECT_FALSE(EstimatorModeld::extended().validate(0.01));
  EXPECT_FALSE(CommandLimitsd().validate());
  EXPECT_FALSE(ActuatorErrorsd().validate());
  EXPECT_FALSE(Disturbanced::paper().validate());
  EXPECT_FALSE(SimulationConfigd::paper(1).validate());
  EXPECT_FALSE(SampledSimulationConfigd().validate());
  EXPECT_FALSE(TrajectoryConstraintsd().validate());
  EXPECT_FALSE(KanayamaTracker<double>::Gains().validate());
  EXPECT_FALSE(SamsonTracker<double>::Gains().validate());
  EXPECT_FALSE(OffsetPointTracker<double>::Gains().validate());
  EXPECT_FALSE(DynamicFeedbackLinearization<double>::Gains().validate());
  EXPECT_FALSE(LtvUnicycleTracker<double>::validate({}, 0.01));
}

TEST(Problem, NamesTheFieldTheBoundAndTheValue) {
  ControllerConfigd c;
  c.tracker.kr = -2;
  Problem p = c.validate();
  EXPECT_EQ(p.fieldName(), "kr");
  EXPECT_EQ(p.requirement, Requirement::kPositive);
  EXPECT_EQ(p.value, -2);
  EXPECT_EQ(p.message(), "unicycle: kr must be > 0, got -2");

  c = ControllerConfigd();
  c.traction.filter_time = 0.001;  // below the period
  p = c.validate();
  EXPECT_EQ(p.fieldName(), "traction.filter_time");
  EXPECT_EQ(p.requirement, Requirement::kInRange);
  EXPECT_EQ(p.lowest, c.period);
  EXPECT_EQ(p.highest, 10);
  EXPECT_EQ(std::string(p.unit), "s");
  EXPECT_EQ(p.value, 0.001);

  c = ControllerConfigd();
  c.input_delay = 20;
  p = c.validate();
  EXPECT_EQ(p.message(), "unicycle: input_delay must be in [0, 16] samples, got 20");

  c = ControllerConfigd();
  c.estimator_model.body_slip_gain = 200;
  p = c.validate();
  EXPECT_EQ(p.fieldName(), "estimator_model.body_slip_gain");
  EXPECT_EQ(p.requirement, Requirement::kRateTimesPeriod);
  EXPECT_EQ(p.value, 200);
  EXPECT_EQ(p.other, c.period);

  c = ControllerConfigd();
  c.limits.max_speed = -1;
  p = c.validate();
  EXPECT_EQ(p.requirement, Requirement::kOther);
  EXPECT_EQ(p.message(), "unicycle: max_speed must be > 0 (or infinite for no limit), got -1");

  c = ControllerConfigd();
  c.estimator.gamma1(0, 1) = 0.1;  // not symmetric
  p = c.validate();
  EXPECT_EQ(p.fieldName(), "gamma1");
  EXPECT_EQ(p.requirement, Requirement::kSymmetric);
  EXPECT_EQ(p.value, 0.1);
  EXPECT_EQ(p.other, 0);

  TrajectoryConstraintsd t;
  t.max_speed = 0.5;
  t.start_speed = 0.7;
  p = t.validate();
  EXPECT_EQ(p.message(), "unicycle: start_speed must be in [0, max_speed = 0.5], got 0.69999999999999996");

  SampledSimulationConfigd s;
  s.duration = 1e17;
  EXPECT_EQ(s.validate().requirement, Requirement::kSampleCount);
  s = SampledSimulationConfigd();
  s.initial_pose.position.x() = std::nan("");
  EXPECT_EQ(s.validate().fieldName(), "initial_pose.position");
  EXPECT_EQ(s.validate().requirement, Requirement::kFiniteEntries);
}

// With several problems the first in the documented order is returned, and the constructor
// raises that one, with the same message.
TEST(Problem, TheFirstIsReturnedAndTheConstructorRaisesIt) {
  ControllerConfigd c;
  c.period = 5;
  c.tracker.kr = std::numeric_limits<double>::infinity();
  const Problem p = c.validate();
  EXPECT_EQ(p.fieldName(), "kr");
  EXPECT_EQ(p.requirement, Requirement::kFinite);
  try {
    Controllerd controller{c};
    FAIL() << "accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), p.message());
  }
  c.tracker.kr = 1;
  EXPECT_EQ(c.validate().fieldName(), "period");

  // A problem stated in words keeps its own message when a later check that shows its value
  // fails too.
  c = ControllerConfigd();
  c.mode = static_cast<HeadingMode>(9);
  c.reversal_angle = 1;  // beyond its bounds as well
  EXPECT_EQ(c.validate().message(),
            "unicycle: mode must be kBidirectional, kForwardOnly, kBackwardOnly or kDirectionOfTravel");
}

// A field's name beyond the buffer is cut, never overrun.
TEST(Problem, ALongFieldNameIsTruncated) {
  const std::string name(200, 'x');
  const Problem p = Problem(name, Requirement::kPositive).appendField(".y");
  EXPECT_EQ(p.fieldName(), name.substr(0, Problem::kFieldCapacity));
  EXPECT_EQ(Problem(name, Requirement::kOther).withText(name).textValue(), name.substr(0, Problem::kTextCapacity));
}

}  // namespace
}  // namespace unicycle::test
