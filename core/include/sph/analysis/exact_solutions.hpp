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

}  // namespace sph::exact
