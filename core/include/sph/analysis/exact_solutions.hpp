#pragma once
// Exact answers the validation cases are held against.
#include <cmath>

namespace sph::exact {

// Start-up plane Poiseuille flow between fixed plates at y = 0 and y = L, driven from rest by a
// body force F along x (Morris, Fox & Zhu 1997, eq. 21):
//   u(y,t) = F/(2ν) y (L - y) - Σ_{n≥0} 4 F L² / (ν π³ (2n+1)³) sin(π y (2n+1)/L) exp(-(2n+1)² π² ν t / L²)
inline double poiseuille_velocity(double y, double t, double L, double F, double nu, int terms = 200) {
  const double pi = 3.14159265358979323846;
  double u = F / (2 * nu) * y * (L - y);
  for (int n = 0; n < terms; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * F * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(pi * y * k / L) *
         std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

// Start-up Couette flow: plate y = 0 at rest, plate y = H moving at V along x from t = 0:
//   u(y,t) = V y/H - (2V/π) Σ_{n≥1} ((-1)^{n+1}/n) sin(nπ y/H) exp(-n² π² ν t / H²)
// (separation of variables; at t = 0 the sum is the Fourier series of V y/H, so u = 0).
inline double couette_velocity(double y, double t, double H, double V, double nu, int terms = 400) {
  const double pi = 3.14159265358979323846;
  double u = V * y / H;
  for (int n = 1; n <= terms; ++n) {
    const double sign = (n % 2 == 1) ? 1.0 : -1.0;
    u -= 2 * V / pi * sign / n * std::sin(n * pi * y / H) * std::exp(-n * n * pi * pi * nu * t / (H * H));
  }
  return u;
}

// Hydrostatic pressure at depth below a free surface: p = ρ g (H - y).
inline double hydrostatic_pressure(double rho, double g, double surface, double y) {
  return rho * g * (surface - y);
}

// Steady two-phase Couette flow (Carvalho 2021, §4.1, eqs. 13-14 with their labels swapped back): plate
// y = 0 at rest, plate y = H at V; phase 1 (μ1) in 0 ≤ y ≤ h1, phase 2 (μ2) above, h2 = H - h1.
//   lower: u = V μ2 y / (μ2 h1 + μ1 h2);  upper: u = V [μ2 h1 + μ1 (y - h1)] / (μ2 h1 + μ1 h2).
inline double two_phase_couette_velocity(double y, double H, double h1, double V, double mu1, double mu2) {
  const double h2 = H - h1;
  const double den = mu2 * h1 + mu1 * h2;
  return y <= h1 ? V * mu2 * y / den : V * (mu2 * h1 + mu1 * (y - h1)) / den;
}

// Steady two-phase plane Poiseuille flow between fixed plates y = 0 and y = H, driven by a body
// acceleration g along x; phase 1 (ρ1, μ1) in 0 ≤ y ≤ h1, phase 2 (ρ2, μ2) above. In each layer
// μ_i u'' = -ρ_i g; u(0) = u(H) = 0, u and the shear stress μ u' continuous at h1:
//   u1 = -ρ1 g y²/(2μ1) + A1 y,   u2 = -ρ2 g y²/(2μ2) + A2 y + B2,
//   μ2 A2 = μ1 A1 + (ρ2 - ρ1) g h1,  B2 = ρ2 g H²/(2μ2) - A2 H,  A1 from continuity of u at h1.
inline double two_phase_poiseuille_velocity(double y, double H, double h1, double g, double rho1, double mu1,
                                            double rho2, double mu2) {
  const double rhs = -rho2 * g * h1 * h1 / (2 * mu2) + rho1 * g * h1 * h1 / (2 * mu1) +
                     (rho2 - rho1) * g * h1 / mu2 * (h1 - H) + rho2 * g * H * H / (2 * mu2);
  const double a1 = rhs / (h1 - mu1 / mu2 * (h1 - H));
  const double a2 = (mu1 * a1 + (rho2 - rho1) * g * h1) / mu2;
  const double b2 = rho2 * g * H * H / (2 * mu2) - a2 * H;
  return y <= h1 ? -rho1 * g * y * y / (2 * mu1) + a1 * y : -rho2 * g * y * y / (2 * mu2) + a2 * y + b2;
}

// Laplace's law for a 2D drop (a cylinder): the pressure inside exceeds the outside by σ/R.
inline double laplace_jump_2d(double sigma, double radius) { return sigma / radius; }

// Rayleigh-Taylor linear growth rate of a mode k with equal kinematic viscosity ν in both fluids
// (the approximation of Duff, Harlow & Hirt 1962, within a few % of Chandrasekhar's exact root):
//   n = sqrt(A k g + ν² k⁴) - ν k²,  A = (ρ_heavy - ρ_light)/(ρ_heavy + ρ_light).
// The layers' finite depths d_h, d_l (to the walls) enter through A k → k (ρ_h - ρ_l)/(ρ_h coth k d_h
// + ρ_l coth k d_l) (Chandrasekhar 1961, §92); for k d ≥ 2π the correction is below 1e-5.
inline double rayleigh_taylor_growth_rate(double k, double g, double rho_heavy, double rho_light, double nu,
                                          double depth_heavy, double depth_light) {
  const double ak = k * (rho_heavy - rho_light) /
                    (rho_heavy / std::tanh(k * depth_heavy) + rho_light / std::tanh(k * depth_light));
  return std::sqrt(ak * g + nu * nu * k * k * k * k) - nu * k * k;
}

}  // namespace sph::exact
