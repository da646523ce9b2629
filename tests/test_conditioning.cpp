// The one conditioning measure of the runtime (conditioning.hpp): the kappa_1
// estimate against kappa_1 computed from the explicit inverse, and the matrix
// a pivot ratio misjudges.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <limits>

#include "hybridyn/conditioning.hpp"
#include "hybridyn/small_inverse.hpp"

namespace hybridyn::test {
namespace {

double exact_kappa_1(const Eigen::MatrixXd& A) { return norm_1(A) * norm_1(Eigen::MatrixXd(A.inverse())); }

double estimate(const Eigen::MatrixXd& A) {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  Eigen::VectorXd x, y, z;
  return condition_estimate(lu, A, x, y, z);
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

TEST(Conditioning, EstimateIsALowerBoundWithinAFactorOfThree) {
  std::srand(7);
  for (int n : {1, 2, 3, 6, 18, 60})
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
      // Graded rows and columns: entries spanning many orders of magnitude.
      for (int i = 0; i < n; ++i) {
        A.row(i) *= std::pow(10.0, (trial % 5) * (i % 3) - 2.0);
        A.col(i) *= std::pow(10.0, -(trial % 4) * (i % 2));
      }
      const double exact = exact_kappa_1(A), est = estimate(A);
      EXPECT_LE(est, exact * (1 + 1e-8)) << "n = " << n << " trial " << trial;
      EXPECT_GE(est, exact / 3) << "n = " << n << " trial " << trial;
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
