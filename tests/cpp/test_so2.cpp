#include "support.hpp"

#include <cmath>

namespace unicycle::test {
namespace {

template <class Scalar>
class SO2Test : public ::testing::Test {};
TYPED_TEST_SUITE(SO2Test, Scalars);

TYPED_TEST(SO2Test, GroupAxioms) {
  using S = TypeParam;
  using G = SO2<S>;
  Random rng(1);
  const S tol = Tol<S>::value;
  for (int i = 0; i < randomCases(); ++i) {
    const G a(S(rng.uniform(-4, 4))), b(S(rng.uniform(-4, 4))), c(S(rng.uniform(-4, 4)));
    // Associativity, identity, inverse.
    EXPECT_TRUE(((a * b) * c).isApprox(a * (b * c), tol));
    EXPECT_TRUE((a * G()).isApprox(a, tol));
    EXPECT_TRUE((G() * a).isApprox(a, tol));
    EXPECT_TRUE((a * a.inverse()).isApprox(G(), tol));
    EXPECT_TRUE((a.inverse() * a).isApprox(G(), tol));
    // Composition is the product of matrices; the action is the matrix-vector product.
    EXPECT_LE(((a * b).matrix() - a.matrix() * b.matrix()).cwiseAbs().maxCoeff(), tol);
    const Vector2<S> x(S(rng.uniform(-3, 3)), S(rng.uniform(-3, 3)));
    EXPECT_LE((a * x - a.matrix() * x).cwiseAbs().maxCoeff(), tol);
    // The matrix is a rotation.
    EXPECT_LE((a.matrix().transpose() * a.matrix() - Matrix2<S>::Identity()).cwiseAbs().maxCoeff(), tol);
    EXPECT_NEAR(a.matrix().determinant(), S(1), tol);
    // SO(2) is abelian.
    EXPECT_TRUE((a * b).isApprox(b * a, tol));
  }
}

TYPED_TEST(SO2Test, ExpLogRoundTripIncludingNextToPi) {
  using S = TypeParam;
  using G = SO2<S>;
  const S pi = detail::pi<S>();
  const S eps = std::numeric_limits<S>::epsilon();
  Random rng(2);
  for (int i = 0; i < randomCases(); ++i) {
    const S w = S(rng.uniform(-M_PI, M_PI));
    EXPECT_NEAR(G::exp(w).log(), w, 4 * eps * pi) << w;
  }
  // Right next to ±π: the log stays in (−π, π] and keeps the sign of the side.
  for (int k = 1; k <= 64; k *= 2) {
    const S below = pi - S(k) * 4 * eps;
    EXPECT_NEAR(G(below).log(), below, 8 * eps * pi);
    EXPECT_NEAR(G(-below).log(), -below, 8 * eps * pi);
  }
  EXPECT_EQ(G::fromCosSin(S(-1), S(0)).log(), pi);
  EXPECT_EQ(G::fromCosSin(S(-1), -S(0)).log(), pi);  // atan2(−0, −1) = −π is mapped to +π
  const S wrapped = G(S(3) * pi / 2).log();          // 3π/2 ↦ −π/2
  EXPECT_NEAR(wrapped, -pi / 2, 8 * eps);
  for (int i = 0; i < randomCases(); ++i) {
    const S l = G(S(rng.uniform(-50, 50))).log();
    EXPECT_GT(l, -pi);
    EXPECT_LE(l, pi);
  }
}

TYPED_TEST(SO2Test, HatVeeAndMatrixExponential) {
  using S = TypeParam;
  using G = SO2<S>;
  Random rng(3);
  for (int i = 0; i < 100; ++i) {
    const S w = S(rng.uniform(-3, 3));
    EXPECT_EQ(G::vee(G::hat(w)), w);
    // exp(hat(w)) by its power series equals the group exponential.
    Matrix2<S> term = Matrix2<S>::Identity(), sum = Matrix2<S>::Identity();
    for (int k = 1; k < 40; ++k) {
      term = term * G::hat(w) / S(k);
      sum += term;
    }
    EXPECT_LE((sum - G::exp(w).matrix()).cwiseAbs().maxCoeff(), Tol<S>::value);
  }
  // vee takes the skew part: vee(M) = (M10 − M01)/2.
  Matrix2<S> m;
  m << S(1), S(-3), S(5), S(2);
  EXPECT_EQ(G::vee(m), S(4));
}

TYPED_TEST(SO2Test, FromMatrixValidatesAndProjects) {
  using S = TypeParam;
  using G = SO2<S>;
  const G r(S(0.7));
  EXPECT_TRUE(G::fromMatrix(r.matrix()).isApprox(r, Tol<S>::value));
  Matrix2<S> reflection;
  reflection << S(1), S(0), S(0), S(-1);
  EXPECT_THROW(G::fromMatrix(reflection), std::invalid_argument);
  Matrix2<S> scaled = S(1.01) * r.matrix();
  try {
    G::fromMatrix(scaled);
    FAIL() << "a scaled matrix was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("matrix"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("tolerance"), std::string::npos);
  }
  // Within a stated tolerance, the nearest rotation is returned.
  const G loose = G::fromMatrix(scaled, S(0.05));
  EXPECT_TRUE(loose.isApprox(r, Tol<S>::value));
  EXPECT_NEAR(loose.normError(), S(0), 4 * std::numeric_limits<S>::epsilon());
  Matrix2<S> nan_matrix = r.matrix();
  nan_matrix(0, 1) = std::numeric_limits<S>::quiet_NaN();
  EXPECT_THROW(G::fromMatrix(nan_matrix), std::invalid_argument);
  EXPECT_THROW(G::fromCosSin(S(0), S(0)), std::invalid_argument);
  EXPECT_TRUE(G::fromCosSin(S(3), S(4)).isApprox(G(std::atan2(S(4), S(3))), Tol<S>::value));
  // finite entries whose norm overflows are still a rotation (an infinite norm made them (0, 0))
  const S largest = std::numeric_limits<S>::max();
  for (const G& r : {G::fromCosSin(largest, largest), G::fromCosSin(-largest, largest / 4)}) {
    EXPECT_NEAR(std::abs(r.normError()), S(0), Tol<S>::value);
  }
  EXPECT_TRUE(G::fromCosSin(largest, largest).isApprox(G(detail::pi<S>() / 4), Tol<S>::value));
}

TYPED_TEST(SO2Test, NoDriftAfterTenMillionCompositions) {
  using S = TypeParam;
  using G = SO2<S>;
  const S step_angle = S(0.001234);
  const G step(step_angle);
  G r;
  const long n = 10'000'000;
  S worst = 0;
  for (long i = 0; i < n; ++i) {
    r = r * step;
    if ((i & 0xFFFF) == 0) worst = std::max(worst, std::abs(r.normError()));
  }
  worst = std::max(worst, std::abs(r.normError()));
  // Still on the group to a few ulps: no drift of ‖(c, s)‖ at all.
  EXPECT_LE(worst, 4 * std::numeric_limits<S>::epsilon());
  EXPECT_LE((r.matrix().transpose() * r.matrix() - Matrix2<S>::Identity()).cwiseAbs().maxCoeff(),
            8 * std::numeric_limits<S>::epsilon());
  // The accumulated angle is n times the stored step angle (double: rounding per step only).
  if constexpr (std::is_same_v<S, double>) {
    const long double stored = std::atan2((long double)step.sin(), (long double)step.cos());
    const double expected = double(std::remainder(stored * n, 2 * 3.141592653589793238462643383279502884L));
    EXPECT_NEAR(r.log(), expected, 1e-6);
  }
}

TYPED_TEST(SO2Test, PlusMinusAndNormalize) {
  using S = TypeParam;
  using G = SO2<S>;
  const G a(S(3.0)), b(S(-3.0));
  // The shortest angle from b to a crosses ±π: 6 − 2π.
  EXPECT_NEAR(a.minus(b), S(6) - 2 * detail::pi<S>(), 16 * std::numeric_limits<S>::epsilon());
  EXPECT_TRUE(b.plus(a.minus(b)).isApprox(a, Tol<S>::value));
  G c = G::fromCosSinUnchecked(S(0.6) * S(1.1), S(0.8) * S(1.1));
  c.normalize();
  EXPECT_NEAR(c.normError(), S(0), 2 * std::numeric_limits<S>::epsilon());
}

}  // namespace
}  // namespace unicycle::test
