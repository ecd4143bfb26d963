#pragma once
// Smoothing kernels with support 2h, as value objects with their constants precomputed
// (docs/physics.md).
//   value(r)       W(r, h)
//   grad_factor(r) F(r) = (1/r) dW/dr, so that  ∇_a W_ab = r_ab · F(|r_ab|)   (r_ab = r_a - r_b).
// F is negative inside the support; callers never pass r = 0 (self pairs are skipped).
#include <cmath>

#include "sph/physics/qualifiers.hpp"

namespace sph {

enum class KernelType { kCubicSpline, kWendlandC2 };

// Cubic B-spline, Monaghan & Lattanzio (1985). q = r/h:
//   W = α_d {1 - 1.5q² + 0.75q³ (q ≤ 1); 0.25(2 - q)³ (1 ≤ q ≤ 2); 0},
//   α_2D = 10/(7πh²), α_3D = 1/(πh³). (The seed's q⁴ in the first branch is a typo.)
template <int D>
struct CubicSplineKernel {
  static constexpr KernelType type = KernelType::kCubicSpline;
  float h, inv_h, alpha, grad_alpha;  // grad_alpha = α_d / h²: dW/dr = (α_d/h) dw/dq

  explicit CubicSplineKernel(float h_) : h(h_), inv_h(1.f / h_) {
    const double pi = 3.14159265358979323846;
    const double a = (D == 2) ? 10.0 / (7.0 * pi * double(h_) * h_) : 1.0 / (pi * double(h_) * h_ * h_);
    alpha = float(a);
    grad_alpha = float(a / (double(h_) * h_));
  }

  SPH_HD float value(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    if (q <= 1.f) return alpha * (1.f - 1.5f * q * q + 0.75f * q * q * q);
    const float t = 2.f - q;
    return alpha * 0.25f * t * t * t;
  }

  // (1/r) dW/dr = α/h² · (1/q) dw/dq.
  SPH_HD float grad_factor(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    if (q <= 1.f) return grad_alpha * (-3.f + 2.25f * q);
    const float t = 2.f - q;
    return grad_alpha * (-0.75f * t * t / q);
  }
};

// Wendland C2, Wendland (1995), the "quintic" of DualSPHysics. q = r/h:
//   W = α_d (1 - q/2)⁴ (2q + 1),  α_2D = 7/(4πh²), α_3D = 21/(16πh³).
//   dW/dq = α_d · (-5q)(1 - q/2)³, so (1/r) dW/dr = -5 α_d/h² (1 - q/2)³.
template <int D>
struct WendlandC2Kernel {
  static constexpr KernelType type = KernelType::kWendlandC2;
  float h, inv_h, alpha, grad_alpha;  // grad_alpha = -5 α_d / h²

  explicit WendlandC2Kernel(float h_) : h(h_), inv_h(1.f / h_) {
    const double pi = 3.14159265358979323846;
    const double a = (D == 2) ? 7.0 / (4.0 * pi * double(h_) * h_)
                              : 21.0 / (16.0 * pi * double(h_) * h_ * h_);
    alpha = float(a);
    grad_alpha = float(-5.0 * a / (double(h_) * h_));
  }

  SPH_HD float value(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    const float t = 1.f - 0.5f * q;
    const float t2 = t * t;
    return alpha * t2 * t2 * (2.f * q + 1.f);
  }

  SPH_HD float grad_factor(float r) const {
    const float q = r * inv_h;
    if (q >= 2.f) return 0.f;
    const float t = 1.f - 0.5f * q;
    return grad_alpha * t * t * t;
  }
};

// h = coefh · sqrt(d) · dp (docs/physics.md, as DualSPHysics defines it).
inline double smoothing_length(int dims, double dp, double coefh) {
  return coefh * std::sqrt(double(dims)) * dp;
}

}  // namespace sph
