// The one conditioning measure of the runtime (conditioning.hpp): the kappa_1
// estimate against kappa_1 computed from the explicit inverse, and the matrix
// a pivot ratio misjudges.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "hybridyn/conditioning.hpp"
#include "hybridyn/lanes.hpp"
#include "hybridyn/small_inverse.hpp"
#include "hybridyn/small_inverse_lanes.hpp"

namespace hybridyn::test {
namespace {

double exact_kappa_1(const Eigen::MatrixXd& A) { return norm_1(A) * norm_1(Eigen::MatrixXd(A.inverse())); }

double estimate(const Eigen::MatrixXd& A) {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  Eigen::VectorXd x, y, z;
  return condition_estimate(lu, A, x, y, z);
}

// The given values and 200,000 doubles of random bits (every exponent, sign
// and class of double).
std::vector<double> with_random_doubles(std::vector<double> v, unsigned seed) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    v.push_back(x);
  }
  return v;
}

// The equilibrations' scale factor: 2^(1 - k) for v = m 2^k, m in [0.5, 1)
// (frexp), where that is a normal double and v is normal, else 1; the
// lane-wise form (without branches) is the scalar one bit for bit.
TEST(Conditioning, InversePowerOfTwoScalesIntoOneToTwoExactlyInBothForms) {
  using L = std::numeric_limits<double>;
  const std::vector<double> v = with_random_doubles(
      {0.0, -0.0, L::denorm_min(), 0.5 * L::min(), std::nextafter(L::min(), 0.0), L::min(), 1.0, 1.5, 3.0, 0.75,
       1e-300, 1e300, 0x1p1022, std::nextafter(0x1p1023, 0.0), 0x1p1023, 1.5 * 0x1p1023, L::max(), L::infinity(),
       -L::infinity(), L::quiet_NaN(), -L::quiet_NaN(), -1.0, -L::min(), -L::max()},
      7);
  int scaled = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = v[i], r = inverse_power_of_two(x);
    int k = 0;
    const bool normal = std::isnormal(x) && x > 0;
    const double expected = normal ? std::ldexp(1.0, 1 - (std::frexp(x, &k), k)) : 1.0;
    const double want = normal && std::isnormal(expected) ? expected : 1.0;
    EXPECT_EQ(std::memcmp(&r, &want, sizeof r), 0) << x << ": " << r << ", expected " << want;
    scaled += r != 1.0;
    Lane lane;
    for (int l = 0; l < kLanes; ++l) lane[l] = v[(i + l) % v.size()];
    const Lane out = lane_inverse_power_of_two(lane);
    for (int l = 0; l < kLanes; ++l) {
      const double one = inverse_power_of_two(lane[l]), got = out[l];  // a copy: no address of a vector element (Clang)
      EXPECT_EQ(std::memcmp(&got, &one, sizeof one), 0) << lane[l] << ": lane " << got << ", scalar " << one;
    }
  }
  EXPECT_GT(scaled, 90000);  // about half of random bits are positive normal numbers in range
}

// The forward dynamics' equilibration scale, 2^-floor(E / 2) for v = 1.f 2^E
// (normal and positive, else 1), from the exponent bits: against frexp and
// ldexp (frexp's k is E + 1) and against inverse_power_of_two(sqrt(v)), and
// the lane-wise form bit for bit the scalar one.
TEST(Conditioning, InverseSqrtPowerOfTwoIsTheExponentsHalfInBothForms) {
  using L = std::numeric_limits<double>;
  std::vector<double> v = with_random_doubles(
      {0.0, -0.0, L::denorm_min(), std::nextafter(L::min(), 0.0), L::min(), 2 * L::min(), 1.0, 2.0, 3.999, 4.0, 0.5,
       0.25, 0.2, 1e-300, 1e300, std::nextafter(4.0, 0.0), L::max(), L::infinity(), -L::infinity(), L::quiet_NaN(),
       -L::quiet_NaN(), -1.0, -L::min()},
      11);
  std::vector<double> edges;  // every power of two and the double below it
  for (int e = -1074; e <= 1023; ++e) {
    edges.push_back(std::ldexp(1.0, e));
    edges.push_back(std::nextafter(std::ldexp(1.0, e), 0.0));
  }
  v.insert(v.end(), edges.begin(), edges.end());
  int scaled = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = v[i], r = inverse_sqrt_power_of_two(x);
    const bool normal = std::isnormal(x) && x > 0;
    int k = 0;
    if (normal) std::frexp(x, &k);
    const int E = k - 1;
    const int half = E >= 0 ? E / 2 : -((-E + 1) / 2);  // floor(E / 2)
    const double want = normal ? std::ldexp(1.0, -half) : 1.0;
    EXPECT_EQ(std::memcmp(&r, &want, sizeof r), 0) << x << ": " << r << ", expected " << want;
    // The same as the power of two of the rounded square root, which the
    // equilibration used before (for every normal positive double: the
    // rounding never reaches the next power of two).
    if (normal) {
      EXPECT_EQ(r, inverse_power_of_two(std::sqrt(x))) << x;
    }
    scaled += r != 1.0;
    Lane lane;
    for (int l = 0; l < kLanes; ++l) lane[l] = v[(i + l) % v.size()];
    const Lane out = lane_inverse_sqrt_power_of_two(lane);
    for (int l = 0; l < kLanes; ++l) {
      const double one = inverse_sqrt_power_of_two(lane[l]), got = out[l];
      EXPECT_EQ(std::memcmp(&got, &one, sizeof one), 0) << lane[l] << ": lane " << got << ", scalar " << one;
    }
  }
  EXPECT_GT(scaled, 90000);
}

TEST(Conditioning, ThePivotRatioTrapIsSeen) {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1e8, 0, 1;  // pivots 1 and 1, yet kappa_1 = (1e8 + 1)^2
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const auto piv = lu.matrixLU().diagonal().cwiseAbs();
  EXPECT_EQ(piv.maxCoeff() / piv.minCoeff(), 1.0);
  EXPECT_NEAR(estimate(A) / exact_kappa_1(A), 1.0, 1e-12);
  EXPECT_GT(estimate(A), kMaxCondition);
}

// A random n x n matrix with graded rows and columns: entries spanning many
// orders of magnitude, by trial.
Eigen::MatrixXd graded_random(int n, int trial) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  for (int i = 0; i < n; ++i) {
    A.row(i) *= std::pow(10.0, (trial % 5) * (i % 3) - 2.0);
    A.col(i) *= std::pow(10.0, -(trial % 4) * (i % 2));
  }
  return A;
}

TEST(Conditioning, EstimateIsALowerBoundWithinAFactorOfThree) {
  std::srand(7);
  for (int n : {1, 2, 3, 6, 18, 60})
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::MatrixXd A = graded_random(n, trial);
      const double exact = exact_kappa_1(A), est = estimate(A);
      EXPECT_LE(est, exact * (1 + 1e-8)) << "n = " << n << " trial " << trial;
      EXPECT_GE(est, exact / 3) << "n = " << n << " trial " << trial;
    }
}

// kappa_1 from the inverse in extended precision (a double inverse is off by
// about u kappa_1 relative, as much as the tolerance below).
double extended_kappa_1(const Eigen::MatrixXd& A) {
  using LMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const LMatrix L = A.cast<long double>();
  const LMatrix Li = Eigen::FullPivLU<LMatrix>(L).inverse();
  auto norm1 = [](const LMatrix& M) { return static_cast<double>(M.cwiseAbs().colwise().sum().maxCoeff()); };
  return norm1(L) * norm1(Li);
}

// The bound from the LU factors is above kappa_1 (graded random matrices,
// kappa_1 up to about 1e9, and Hilbert matrices up to 3e7), and condition_for_limit decides a
// limit as the estimate does: for a limit below the estimate, just above it,
// between the estimate and the bound (where the two agree to rounding, as for
// some 2 x 2 matrices, bound_proves_limit's margin leaves it to the
// estimate), and above the bound. Singular and NaN matrices get
// an infinite bound.
TEST(Conditioning, TheBoundIsAboveKappaAndDecidesALimitAsTheEstimateDoes) {
  std::srand(5);
  std::vector<Eigen::MatrixXd> cases;
  for (int n : {1, 2, 3, 6, 18, 60})
    for (int trial = 0; trial < 20; ++trial) cases.push_back(graded_random(n, trial));
  for (int n : {3, 5, 6}) {
    Eigen::MatrixXd H(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) H(i, j) = 1.0 / (i + j + 1);
    cases.push_back(H);
  }
  double worst = 1;
  for (const Eigen::MatrixXd& A : cases) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    Eigen::VectorXd x, y, z;
    const double bound = condition_bound(lu, A, y), est = condition_estimate(lu, A, x, y, z);
    const double exact = extended_kappa_1(A);
    // The bound is of the matrix the computed factors represent: A's kappa_1
    // to about n u kappa_1 relative.
    EXPECT_GE(bound, exact * (1 - 1e-15 * A.rows() * exact)) << "n = " << A.rows();
    worst = std::max(worst, bound / exact);
    for (double limit : {est / 2, est * (1 + 1e-9), std::sqrt(est * bound), bound * 2}) {
      const double decided = condition_for_limit(lu, A, limit, x, y, z);
      EXPECT_EQ(decided <= limit, est <= limit) << "n = " << A.rows() << ", limit " << limit;
      if (!(decided <= limit)) {
        EXPECT_EQ(decided, est);
      }
    }
  }
  std::printf("[ bound ] %zu matrices: the bound at most %.3g times kappa_1\n", cases.size(), worst);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(3, 3), N = Eigen::MatrixXd::Identity(3, 3);
  S(0, 0) = 1;
  N(1, 1) = std::nan("");
  for (const Eigen::MatrixXd& A : {S, N}) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    Eigen::VectorXd y;
    EXPECT_TRUE(std::isinf(condition_bound(lu, A, y)));
  }
}

TEST(Conditioning, SingularAndNonFiniteMatricesAreInfinite) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3, 3);
  A(0, 0) = 1;
  EXPECT_TRUE(std::isinf(estimate(A)));
  Eigen::MatrixXd B = Eigen::MatrixXd::Identity(3, 3);
  B(1, 1) = std::nan("");
  EXPECT_TRUE(std::isinf(estimate(B)));
  EXPECT_EQ(estimate(Eigen::MatrixXd(0, 0)), 1.0);
}

// The estimate on a fixed-size matrix (its loops unrolled at compile time)
// is the dynamic-size one (to rounding: Eigen's fixed-size LU orders some
// sums differently).
template <int N>
void expect_fixed_estimate_is_the_dynamic_one() {
  std::srand(11 + N);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Random();
    for (int i = 0; i < N; ++i) A.row(i) *= std::pow(10.0, (trial % 4) * (i % 3) - 1.0);
    Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu(A);
    Eigen::Matrix<double, N, 1> x, y, z;
    const double fixed = condition_estimate(lu, A, x, y, z), dynamic = estimate(A);
    EXPECT_NEAR(fixed / dynamic, 1.0, 1e-12) << "N = " << N << " trial " << trial;
  }
}
TEST(Conditioning, FixedSizeEstimateIsTheDynamicOne) {
  expect_fixed_estimate_is_the_dynamic_one<1>();
  expect_fixed_estimate_is_the_dynamic_one<2>();
  expect_fixed_estimate_is_the_dynamic_one<3>();
  expect_fixed_estimate_is_the_dynamic_one<6>();
}

// small_inverse (Gauss-Jordan with partial pivoting) against the inverse in
// extended precision (full-pivot LU in long double): |X - A^-1| / |A^-1|
// within a small multiple of kappa_1 times the unit roundoff, on graded
// matrices and on one whose first pivot is zero (row exchange needed).
template <int N>
void expect_small_inverse_is_accurate() {
  std::srand(3 + N);
  using L = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  double worst = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Random(), X;
    for (int i = 0; i < N; ++i) {
      A.row(i) *= std::pow(10.0, (trial % 5) * (i % 3) - 2.0);
      A.col(i) *= std::pow(10.0, -(trial % 3) * (i % 2));
    }
    if (trial == 0 && N > 1) A(0, 0) = 0;
    ASSERT_TRUE(small_inverse<N>(A, X)) << "N = " << N << " trial " << trial;
    const L ref = Eigen::FullPivLU<L>(L(A.template cast<long double>())).inverse();
    const double err = static_cast<double>((L(X.template cast<long double>()) - ref).cwiseAbs().maxCoeff() /
                                           ref.cwiseAbs().maxCoeff());
    const double kappa = norm_1(A) * norm_1(Eigen::MatrixXd(ref.template cast<double>()));
    EXPECT_LT(err, 10.0 * N * kappa * 1.1e-16) << "N = " << N << " trial " << trial << ", kappa_1 " << kappa;
    worst = std::max(worst, err / kappa);
  }
  std::printf("[ small_inverse ] N = %d: largest error / kappa_1 %.2e\n", N, worst);
}
TEST(Conditioning, SmallInverseIsAccurateAgainstExtendedPrecision) {
  expect_small_inverse_is_accurate<1>();
  expect_small_inverse_is_accurate<2>();
  expect_small_inverse_is_accurate<3>();
  expect_small_inverse_is_accurate<4>();
  expect_small_inverse_is_accurate<6>();
}

// The in-place elimination computes the numbers of the textbook form on
// [A | I] (pivot row scaled, every other row reduced over all 2N columns),
// written here plainly as the reference, and refuses where it does: equal
// to the last bit, once zeros are given one sign (the forms may differ in
// the sign of a zero, 0 - f / p against -0 - f / p where f / p is 0).
template <int N>
bool inverse_on_augmented_matrix(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>& X) {
  Eigen::Matrix<double, N, 2 * N> a;
  a << A, Eigen::Matrix<double, N, N>::Identity();
  for (int k = 0; k < N; ++k) {
    int p = k;
    for (int i = k + 1; i < N; ++i)
      if (std::fabs(a(i, k)) > std::fabs(a(p, k))) p = i;
    if (!(std::fabs(a(p, k)) > 0) || !std::isfinite(a(p, k))) return false;
    a.row(k).swap(a.row(p));
    a.row(k) *= 1.0 / a(k, k);
    for (int i = 0; i < N; ++i)
      if (i != k) a.row(i) -= a(i, k) * a.row(k);
  }
  X = a.template rightCols<N>();
  return X.allFinite();
}
template <int N>
std::array<std::uint64_t, N * N> bits_with_unsigned_zeros(const Eigen::Matrix<double, N, N>& X) {
  std::array<std::uint64_t, N * N> b{};
  for (int i = 0; i < N * N; ++i) {
    const double v = X.data()[i] == 0 ? 0.0 : X.data()[i];
    std::memcpy(&b[i], &v, sizeof v);
  }
  return b;
}
template <int N>
void expect_small_inverse_is_the_augmented_form() {
  int refused = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::srand(100 * N + trial);
    Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Random(), X, ref = Eigen::Matrix<double, N, N>::Zero();
    if (trial % 2) {
      // Small integers, about a quarter of them zero: exact zeros, ties
      // between pivot candidates, singular matrices.
      for (int i = 0; i < N * N; ++i) A.data()[i] = std::rand() % 4 == 0 ? 0.0 : std::rand() % 7 - 3;
    } else {
      for (int i = 0; i < N; ++i) A.row(i) *= std::pow(10.0, (trial % 7) * (i % 3) - 4.0);
    }
    const bool regular = small_inverse<N>(A, X);
    ASSERT_EQ(regular, inverse_on_augmented_matrix<N>(A, ref)) << "N = " << N << " trial " << trial << "\n" << A;
    if (!regular) {
      ++refused;
      continue;
    }
    ASSERT_TRUE(bits_with_unsigned_zeros<N>(X) == bits_with_unsigned_zeros<N>(ref))
        << "N = " << N << " trial " << trial << "\n" << X - ref;
  }
  EXPECT_GT(refused, 0) << "N = " << N << ": the integer matrices should include singular ones";
}
TEST(Conditioning, SmallInverseInPlaceGivesTheNumbersOfTheAugmentedForm) {
  expect_small_inverse_is_the_augmented_form<1>();
  expect_small_inverse_is_the_augmented_form<2>();
  expect_small_inverse_is_the_augmented_form<3>();
  expect_small_inverse_is_the_augmented_form<4>();
  expect_small_inverse_is_the_augmented_form<5>();
  expect_small_inverse_is_the_augmented_form<6>();
}

// finite_lanes (lanes.hpp, on the bits) against std::isfinite: values of
// every class (zeros of both signs, subnormals, the largest double, both
// infinities, quiet and signalling NaNs with and without sign) at random places.
TEST(Conditioning, FiniteLanesAreThoseWithOnlyFiniteValues) {
  std::mt19937_64 rng(5);
  const double special[] = {0.0, -0.0, 5e-324, -2.2e-308, std::numeric_limits<double>::max(),
                            -std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                            -std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::signaling_NaN()};
  const int n_special = sizeof special / sizeof special[0];
  int finite_seen = 0, not_finite_seen = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = static_cast<int>(rng() % 20);
    std::vector<std::vector<double>> rows(kLanes, std::vector<double>(n));
    const double* x[kLanes];
    unsigned expected = 0;
    for (int l = 0; l < kLanes; ++l) {
      bool finite = true;
      for (double& v : rows[l]) {
        v = rng() % 8 == 0 ? special[rng() % n_special] : std::ldexp(double(rng() % 1000) - 500, int(rng() % 200) - 100);
        finite = finite && std::isfinite(v);
      }
      x[l] = rows[l].data();
      expected |= (finite ? 1u : 0u) << l;
      finite_seen += finite;
      not_finite_seen += !finite;
    }
    ASSERT_EQ(finite_lanes(x, n), expected) << "trial " << trial;
  }
  EXPECT_GT(finite_seen, 1000);
  EXPECT_GT(not_finite_seen, 1000);
}

// small_inverse_lanes: each lane is small_inverse_rows of that lane's matrix,
// bit for bit (the signs of zeros too), and refused where it refuses. The
// lanes' matrices: small integers with ties and exact zeros (singular ones
// among them), rows scaled over orders of magnitude, a NaN or an infinity in
// one lane, and the same matrix in every lane (the rows then exchanged whole).
template <int N>
void expect_small_inverse_lanes_are_the_one_matrix_inverse(int& refused, int& mixed_pivots) {
  std::mt19937_64 rng(17 * N);
  std::uniform_int_distribution<int> small(-3, 3), kind(0, 5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 600; ++trial) {
    double a[kLanes][N][N];
    for (int l = 0; l < kLanes; ++l) {
      const int k = trial % 7 == 0 && l > 0 ? -1 : kind(rng);  // -1: lane 0's matrix again
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
          if (k < 0) a[l][i][j] = a[0][i][j];
          else if (k <= 2) a[l][i][j] = rng() % 4 == 0 ? 0.0 : small(rng);
          else a[l][i][j] = uniform(rng) * std::pow(10.0, (k - 3) * 4.0 * (i % 3) - 4.0);
        }
      if (k == 5 && rng() % 3 == 0)
        a[l][rng() % N][rng() % N] = rng() % 2 ? std::numeric_limits<double>::quiet_NaN()
                                               : -std::numeric_limits<double>::infinity();
    }
    Lane A[N][N], X[N][N];
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        for (int l = 0; l < kLanes; ++l) A[i][j][l] = a[l][i][j];
    const unsigned done = small_inverse_lanes<N>(A, X);
    std::vector<int> first_pivot(kLanes);
    for (int l = 0; l < kLanes; ++l) {
      double x[N][N];
      const bool regular = small_inverse_rows<N>(a[l], x);
      ASSERT_EQ((done >> l & 1) != 0, regular) << "N = " << N << " trial " << trial << " lane " << l;
      refused += !regular;
      int differ = 0;
      for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) {
          const double got = X[i][j][l];
          differ += std::memcmp(&got, &x[i][j], sizeof got) != 0;
        }
      EXPECT_EQ(differ, 0) << "N = " << N << " trial " << trial << " lane " << l;
      int p = 0;  // the lane's first pivot row
      for (int i = 1; i < N; ++i)
        if (std::fabs(a[l][i][0]) > std::fabs(a[l][p][0])) p = i;
      first_pivot[l] = p;
    }
    mixed_pivots += std::count(first_pivot.begin(), first_pivot.end(), first_pivot[0]) != kLanes;
  }
}
TEST(Conditioning, SmallInverseLanesAreTheOneMatrixInverseBitForBit) {
  int refused = 0, mixed_pivots = 0;
  expect_small_inverse_lanes_are_the_one_matrix_inverse<1>(refused, mixed_pivots);
  expect_small_inverse_lanes_are_the_one_matrix_inverse<2>(refused, mixed_pivots);
  expect_small_inverse_lanes_are_the_one_matrix_inverse<3>(refused, mixed_pivots);
  expect_small_inverse_lanes_are_the_one_matrix_inverse<4>(refused, mixed_pivots);
  expect_small_inverse_lanes_are_the_one_matrix_inverse<5>(refused, mixed_pivots);
  expect_small_inverse_lanes_are_the_one_matrix_inverse<6>(refused, mixed_pivots);
  // The cases the lanes must handle did occur: refused lanes beside regular
  // ones, and lanes that exchange different rows.
  EXPECT_GT(refused, 100);
  EXPECT_GT(mixed_pivots, 1000);
}

// A NaN anywhere makes the norm NaN, also when a larger finite column
// follows it (a comparison against NaN is false either way round).
TEST(Conditioning, NormAndMaximumKeepANan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(max_keeping_nan(nan, 1.0)));
  EXPECT_TRUE(std::isnan(max_keeping_nan(1.0, nan)));
  EXPECT_EQ(max_keeping_nan(1.0, 2.0), 2.0);
  EXPECT_EQ(max_keeping_nan(2.0, 1.0), 2.0);
  for (int c = 0; c < 3; ++c) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(1, 2) = 5;  // the largest column is the last
    A(0, c) = nan;
    EXPECT_TRUE(std::isnan(norm_1(A))) << "NaN in column " << c;
  }
  EXPECT_EQ(norm_1(Eigen::Matrix2d::Identity()), 1.0);
}

TEST(Conditioning, SmallInverseRefusesSingularAndNonFiniteMatrices) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), X;
  A(0, 0) = 1;
  EXPECT_FALSE(small_inverse<3>(A, X));
  EXPECT_TRUE(X.array().isNaN().all());  // the refusal leaves no half-computed inverse
  Eigen::Matrix3d B;
  B << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // rows 1 and 2 dependent
  EXPECT_FALSE(small_inverse<3>(B, X));  // elimination leaves an exact zero pivot
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();
  C(1, 1) = std::nan("");
  EXPECT_FALSE(small_inverse<3>(C, X));
  EXPECT_TRUE(X.array().isNaN().all());
  C(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(small_inverse<3>(C, X));
  C(1, 1) = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(small_inverse<3>(C, X));
  EXPECT_TRUE(X.array().isNaN().all());
}

}  // namespace
}  // namespace hybridyn::test
