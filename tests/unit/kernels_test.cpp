// Every kernel, 2D and 3D: normalisation ∫W = 1, zero gradient sum on a lattice, positivity,
// compact support, and the analytic gradient against a finite difference.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/physics/kernels.hpp"

namespace {

template <class K>
struct KernelCase {
  using Kernel = K;
};

template <class T>
class KernelTest : public ::testing::Test {};

template <int D_, template <int> class K_>
struct KD {
  static constexpr int D = D_;
  using Kernel = K_<D_>;
};
using Kernels = ::testing::Types<KD<2, sph::CubicSplineKernel>, KD<3, sph::CubicSplineKernel>,
                                 KD<2, sph::WendlandC2Kernel>, KD<3, sph::WendlandC2Kernel>>;
TYPED_TEST_SUITE(KernelTest, Kernels);

// Midpoint quadrature of W over a fine lattice covering the support.
TYPED_TEST(KernelTest, IntegratesToOne) {
  constexpr int D = TypeParam::D;
  const float h = 0.37f;
  typename TypeParam::Kernel k(h);
  const int n = D == 2 ? 400 : 120;
  const double dx = 4.0 * h / n;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < (D == 3 ? n : 1); ++l) {
        const double x = -2 * h + (i + 0.5) * dx, y = -2 * h + (j + 0.5) * dx;
        const double z = D == 3 ? -2 * h + (l + 0.5) * dx : 0;
        sum += k.value(float(std::sqrt(x * x + y * y + z * z)));
      }
  sum *= std::pow(dx, D);
  EXPECT_NEAR(sum, 1.0, 2e-4);
}

TYPED_TEST(KernelTest, PositiveInsideZeroOutside) {
  typename TypeParam::Kernel k(1.0f);
  for (float r = 0; r < 1.999f; r += 0.01f) {
    EXPECT_GT(k.value(r), 0.f) << r;
    if (r > 0) EXPECT_LT(k.grad_factor(r), 0.f) << r;
  }
  EXPECT_EQ(k.value(2.f), 0.f);
  EXPECT_EQ(k.value(2.5f), 0.f);
  EXPECT_EQ(k.grad_factor(2.f), 0.f);
}

// (1/r) dW/dr against a central difference of W.
TYPED_TEST(KernelTest, GradientMatchesFiniteDifference) {
  const float h = 0.5f;
  typename TypeParam::Kernel k(h);
  for (double r = 0.05 * h; r < 1.98 * h; r += 0.037 * h) {
    const double e = 1e-4 * h;
    const double dwdr = (double(k.value(float(r + e))) - k.value(float(r - e))) / (2 * e);
    const double scale = std::abs(k.grad_factor(float(0.5 * h))) * h;
    EXPECT_NEAR(k.grad_factor(float(r)) * r, dwdr, 2e-3 * scale) << "r/h = " << r / h;
  }
}

// On a full regular lattice, Σ_b ∇_a W_ab = 0 by symmetry, and Σ_b V_b W_ab ≈ 1.
TYPED_TEST(KernelTest, LatticeSums) {
  constexpr int D = TypeParam::D;
  const float dp = 0.1f;
  const float h = float(sph::smoothing_length(D, dp, 1.2));
  typename TypeParam::Kernel k(h);
  double g[3] = {0, 0, 0}, w = 0;
  const int m = 6;
  // Particle a sits at a lattice point offset from the origin by a fraction of dp.
  const double ax = 0.0, ay = 0.0, az = 0.0;
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int l = (D == 3 ? -m : 0); l <= (D == 3 ? m : 0); ++l) {
        const double rx = ax - i * dp, ry = ay - j * dp, rz = az - l * dp;
        const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
        w += k.value(float(r)) * std::pow(dp, D);
        if (r == 0) continue;
        const double f = k.grad_factor(float(r));
        g[0] += rx * f;
        g[1] += ry * f;
        g[2] += rz * f;
      }
  EXPECT_NEAR(w, 1.0, 0.02);
  for (double gi : g) EXPECT_NEAR(gi, 0.0, 1e-3);
}

TEST(SmoothingLength, FromSpacing) {
  EXPECT_NEAR(sph::smoothing_length(2, 0.01, 1.0), 0.01 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(sph::smoothing_length(3, 0.01, 1.5), 0.015 * std::sqrt(3.0), 1e-15);
}

}  // namespace
