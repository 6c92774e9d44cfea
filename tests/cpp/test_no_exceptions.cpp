// The library compiled as firmware compiles it: -fno-exceptions -fno-rtti, the geometric law
// alone (UNICYCLE_NO_BASELINES) and the compact exponential (UNICYCLE_COMPACT_EXPONENTIAL).
// UNICYCLE_NO_EXCEPTIONS is set by itself, validate() still returns the first problem, and every
// throw site calls the handler set with setProblemHandler (the default, none: std::abort).
#include <gtest/gtest.h>
#include <unicycle/controller.hpp>
#include <unicycle/plant.hpp>
#include <unicycle/references.hpp>

#include <cstdio>
#include <cstdlib>
#include <limits>

#ifndef UNICYCLE_NO_EXCEPTIONS
#error "UNICYCLE_NO_EXCEPTIONS must be set where the compiler has exceptions off"
#endif
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "this test is compiled with -fno-exceptions"
#endif
#if !defined(UNICYCLE_NO_BASELINES) || !defined(UNICYCLE_COMPACT_EXPONENTIAL)
#error "this test is compiled as the firmware is, with UNICYCLE_NO_BASELINES and UNICYCLE_COMPACT_EXPONENTIAL"
#endif

namespace unicycle::test {
namespace {

/// What a firmware's handler does: reports the problem, then stops (here: exit code 3).
void reportAndExit(const Problem& problem) {
  std::fprintf(stderr, "%s\n", problem.message().c_str());
  std::fflush(stderr);
  std::_Exit(3);
}

/// A handler that returns: the library aborts after it.
void returns(const Problem&) {}

ControllerConfigf badGain() {
  ControllerConfigf c;
  c.tracker.kr = -1;
  return c;
}

TEST(NoExceptions, ValidateReturnsTheProblem) {
  const Problem p = badGain().validate();
  EXPECT_EQ(p.fieldName(), "kr");
  EXPECT_EQ(p.requirement, Requirement::kPositive);
  EXPECT_EQ(p.value, -1);
  EXPECT_FALSE(ControllerConfigf().validate());
}

// The messages' numbers, written by arithmetic alone, read as printf's %.9g writes them.
TEST(NoExceptions, NumbersAreWrittenAsPrintfWritesThem) {
  const double values[] = {0.9,
                           1e-6,
                           0.001,
                           123456789,
                           1234567891,
                           1.5e300,
                           5e-324,
                           0.1,
                           1.0 / 3,
                           -2.0 / 3,
                           -7.25,
                           1e22,
                           99999.5,
                           6.02214076e23,
                           3.0e-5,
                           1e-5,
                           1e9,
                           -0.0,
                           1,
                           2.5e-310,
                           1.7976931348623157e308,
                           0.05,
                           16,
                           314.159265358979,
                           1e-300,
                           42.000001,
                           8.5e8,
                           1e6};
  for (const double x : values) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "%.9g", x);
    EXPECT_EQ(detail::compactText(x), expected) << x;
  }
  EXPECT_EQ(detail::compactText(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(detail::compactText(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(detail::compactText(std::nan("")), "nan");
}

// Built without the baselines, a configuration that asks for one is refused, naming the law.
TEST(NoExceptions, ALawThatIsNotBuiltIsRefused) {
  for (const Law law :
       {Law::kKanayama, Law::kSamson, Law::kOffsetPoint, Law::kDynamicFeedbackLinearization, Law::kLtv}) {
    ControllerConfigf c;
    c.law = law;
    const Problem p = c.validate();
    EXPECT_EQ(p.fieldName(), "law");
    EXPECT_NE(p.message().find("the baselines are not built (UNICYCLE_NO_BASELINES)"), std::string::npos);
  }
}

TEST(NoExceptionsDeathTest, TheConstructorCallsTheHandler) {
  EXPECT_EXIT(
      {
        setProblemHandler(reportAndExit);
        Controllerf controller{badGain()};
      },
      testing::ExitedWithCode(3), "unicycle: kr must be > 0, got -1");
  // A throw site of its own (the reference's builder) reaches the same handler.
  EXPECT_EXIT(
      {
        setProblemHandler(reportAndExit);
        references::line<float>(Vector2<float>::Zero(), Vector2<float>(std::nanf(""), 0));
      },
      testing::ExitedWithCode(3), "unicycle: ");
}

TEST(NoExceptionsDeathTest, WithoutAHandlerOrWhenItReturnsTheLibraryAborts) {
  EXPECT_DEATH(
      {
        setProblemHandler(nullptr);
        Controllerf controller{badGain()};
      },
      "");
  EXPECT_DEATH(
      {
        setProblemHandler(returns);
        Controllerf controller{badGain()};
      },
      "");
}

// A valid configuration never reaches the handler: the Controller runs the paper's square.
TEST(NoExceptionsDeathTest, AValidControllerNeverCallsIt) {
  setProblemHandler(reportAndExit);
  Controllerf controller{ControllerConfigf()};
  const auto square = references::square<float>();
  const Unicycle<float> robot;
  Pose<float> pose;
  controller.reset(pose.position, pose.heading);
  for (int k = 0; k < 3000; ++k) {  // 30 s: the first side
    const Time t = k * 0.01;
    const auto result = controller.command(t, pose.position, pose.heading, square);
    ASSERT_FALSE(isFault(result.status));
    pose = robot.exactStep(pose, result.command.speed, result.command.yaw_rate, 0.01f, t);
  }
  EXPECT_LT((pose.position - square.evaluate(30.0).position).norm(), 0.01f);
  setProblemHandler(nullptr);
}

}  // namespace
}  // namespace unicycle::test
