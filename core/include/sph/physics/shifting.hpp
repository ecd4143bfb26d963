#pragma once
// Particle shifting (Xu et al. 2009; Lind et al. 2012, Fick's-law form; Skillen et al. 2013 for
// D; docs/physics.md):
//   δr_a = -D ∇C_a,  D = A h |v_a| Δt,  ∇C_a = Σ_b V_b ∇_a W_ab   (particle concentration)
// Shifted quantities are corrected to first order: ψ_a ← ψ_a + δr_a·∇ψ_a, with
//   ∇ψ_a = Σ_b V_b (ψ_b - ψ_a) ∇_a W_ab over fluid neighbours (velocity) and over neighbours of a's
//   own phase (density, which jumps at an interface).
// Free surface: a particle whose position divergence ∇·r_a = -Σ_b V_b r_ab·∇_a W_ab (≈ d inside
// the fluid) is under the threshold is not shifted, as in DualSPHysics (its ShiftTFS), because
// ∇C there points into the fluid only for lack of neighbours, not of order.
// Interface (two phases): the component of δr along the interface normal n = ∇C_colour/|∇C_colour|
// is removed, so shifting moves a particle along the interface and never across it.
// Modes as DualSPHysics': ignore boundaries (walls not counted in ∇C: particles drift towards
// walls a little) or full (walls counted).
// δr is linear in Δt, so the pair loop stores its rate δr/Δt and the update multiplies by Δt.
#include "sph/physics/qualifiers.hpp"
#include "sph/physics/vec.hpp"

namespace sph {

struct NoShifting {
  static constexpr bool enabled = false;
};

struct LindShifting {
  static constexpr bool enabled = true;
  float a_h;                   // A·h, m
  float free_surface_div;      // ∇·r threshold
  bool count_boundaries;       // "full" mode
  float min_colour_grad;       // 1/m: above it a particle is at the interface
};

template <int D>
struct ShiftAccumulator {
  Vec<D> grad_c = Vec<D>::zero();       // ∇C, 1/m
  float div_r = 0.f;                    // ∇·r
  Vec<D> grad_rho = Vec<D>::zero();     // kg/m⁴
  float grad_v[D][D] = {};              // ∂v_i/∂x_j, 1/s
  Vec<D> colour = Vec<D>::zero();       // ∇C of the phase colour, 1/m (two phases)
};

// One neighbour's share. `same_phase` false for walls; the colour is accumulated by the caller.
template <int D>
SPH_HD void shift_pair(const LindShifting& s, float vol_b, float fac, const Vec<D>& r_ab, float r2,
                       const Vec<D>& v_ba, float drho_ba, bool b_is_fluid, bool same_phase,
                       ShiftAccumulator<D>& acc) {
  const Vec<D> g = fac * r_ab;  // ∇_a W_ab
  acc.div_r -= vol_b * r2 * fac;
  if (b_is_fluid || s.count_boundaries) acc.grad_c += vol_b * g;
  if (b_is_fluid) {
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) acc.grad_v[i][j] += vol_b * v_ba[i] * g[j];
  }
  if (same_phase) acc.grad_rho += (vol_b * drho_ba) * g;
}

// What the update applies per unit Δt: δr/Δt and the matching corrections of v and ρ.
template <int D>
struct ShiftRate {
  Vec<D> dr = Vec<D>::zero();  // m/s
  Vec<D> dv = Vec<D>::zero();  // m/s²
  float drho = 0.f;            // kg/m³/s
};

template <int D>
SPH_HD ShiftRate<D> shift_rate(const LindShifting& s, const ShiftAccumulator<D>& acc, const Vec<D>& v_a) {
  ShiftRate<D> r;
  if (acc.div_r < s.free_surface_div) return r;
  const float speed = sqrtf(dot(v_a, v_a));
  Vec<D> dr = (-s.a_h * speed) * acc.grad_c;
  const float c2 = dot(acc.colour, acc.colour);
  if (c2 > s.min_colour_grad * s.min_colour_grad) {
    const float along = dot(dr, acc.colour) / c2;
    dr = dr - along * acc.colour;
  }
  r.dr = dr;
  for (int i = 0; i < D; ++i) {
    float dv = 0.f;
    for (int j = 0; j < D; ++j) dv += acc.grad_v[i][j] * dr[j];
    r.dv[i] = dv;
  }
  r.drho = dot(acc.grad_rho, dr);
  return r;
}

// The shift applied to a fluid particle's new state over a step of length dt.
template <int D>
SPH_HD void apply_shift(double dt, const float* dr, const float* dv, float drho, double* pos, float* vel, float& rho) {
  const float dtf = float(dt);
  for (int d = 0; d < D; ++d) {
    pos[d] += dt * double(dr[d]);
    vel[d] += dtf * dv[d];
  }
  rho += dtf * drho;
}

}  // namespace sph
