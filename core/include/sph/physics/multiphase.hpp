#pragma once
// The two-phase pair law (docs/physics.md), written once for every backend like fluid_interaction.hpp.
//
// Each phase has its own ρ0, c0, γ and particle mass; every term below uses volumes V_b = m_b/ρ_b
// so that the density jump at the interface is not smeared (Colagrossi & Landrini 2003):
//   continuity  dρ_a/dt = ρ_a Σ_b V_b v_ab·∇_a W_ab                    (+ δ-SPH within a phase)
//   pressure    dv_a/dt = -Σ_b m_b (P_a + P_b)/(ρ_a ρ_b) ∇_a W_ab      (seed eq. 11)
//   P = B_k[(ρ/ρ0_k)^γ_k - 1] + P_f                                   (Mokos 2013, P_f background)
//
// Cohesion of the lighter phase (Mokos 2013; Mokos et al. 2015; Carvalho 2021, §3.2.2). Carvalho writes
// the EOS term as -aρ² with a = 1.5 g (ρ_heavy/ρ_light) L, whose units are m²/s², so -aρ² is not
// a pressure; we read it as P_c = -a ρ²/ρ0 (Pa), and apply it once, through its gradient
// -(1/ρ_a)∇P_c = 2a (ρ_a/ρ0) ∇ρ/ρ_a ≈ 2a (ρ_a/ρ0) Σ_b V_b ∇_a W_ab over neighbours of the same
// phase and the walls. (The seed's eq. 11 prints 2aρ_a², again not an acceleration.) P_c is left
// out of the pressure term: counting it in both would double the cohesion. Walls count as the
// phase's own neighbours so that the sum sees only the interface: without them the lighter phase
// is pulled off every wall it touches (a closed air-over-water tank then opens a gap under its
// lid and the whole tank is compressed by ~aρ0: measured 4 kPa in layers_air_water_2d).
//
// Viscosity across the interface:
//   artificial: Π_ab with α_ab = (α_a + α_b)/2 and c̄_ab = (c0_a + c0_b)/2 (DualSPHysics' means);
//   laminar (Morris et al. 1997, variable viscosity):
//     dv_a/dt += Σ_b m_b (μ_a + μ_b) r_ab·∇_a W_ab / (ρ_a ρ_b (r² + η²)) v_ab with μ_a + μ_b
//     replaced by 2 μ̄_ab,
//     μ̄_ab = 2 μ_a μ_b / (μ_a + μ_b), the harmonic mean. It keeps the shear stress μ du/dy
//     continuous across a sharp viscosity jump, which the arithmetic mean does not (the two-phase
//     Couette case measures it). For μ_a = μ_b it is the single-phase Lo & Shao term.
//   A wall neighbour takes the viscosity of the fluid particle it meets.
#include <cstdint>

#include "sph/physics/density_diffusion.hpp"
#include "sph/physics/eos.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/qualifiers.hpp"
#include "sph/physics/vec.hpp"
#include "sph/physics/viscosity.hpp"

namespace sph {

constexpr int kMaxPhases = 2;

// Constants of one phase (or of the walls, which take one phase's EOS and mass).
struct PhaseProps {
  TaitEos eos;
  float mass;      // particle mass, kg
  float alpha;     // artificial viscosity α
  float mu;        // dynamic viscosity ρ0 ν, Pa s (laminar)
  float cohesion;  // 2a/ρ0, m⁵/(kg s²); 0 for a phase without cohesion
};

// The phase model's compile-time switches (Features' PhaseModel).
struct SinglePhase {
  static constexpr bool multiphase = false;
  static constexpr bool surface_tension = false;
};
template <bool SurfaceTension>
struct TwoPhase {
  static constexpr bool multiphase = true;
  static constexpr bool surface_tension = SurfaceTension;
};

template <class DiffusionT>
struct MultiphaseParams {
  PhaseProps phase[kMaxPhases];
  PhaseProps wall;
  DiffusionT diffusion[kMaxPhases];  // δ-SPH of each phase (its own ρ0, B for Fourtakas)
  float background;                   // P_f, Pa
  float sigma;                        // surface tension of the pair, N/m

  // The pressure the pair law uses (Tait + background; cohesion enters as its own term).
  SPH_HD float pressure(float rho, int ph) const { return phase[ph].eos.pressure(rho) + background; }
  SPH_HD float wall_pressure(float rho) const { return wall.eos.pressure(rho) + background; }
};

// What a fluid particle a gathers from one neighbour b, two phases: its acceleration (without the
// body force) and dρ_a/dt. m_b and V_b come from b's phase (or the walls'); `v_visc` is the
// velocity difference the viscous term sees (a laminar wall's no-slip velocity).
template <class Viscosity, class Diffusion, int D>
SPH_HD void multiphase_pair(const MultiphaseParams<Diffusion>& mp, const Viscosity&, float h, float eta2,
                            const PairGeometry<D>& g, const ParticleState<D>& a, const ParticleState<D>& b,
                            bool b_is_fluid, const Vec<D>& v_visc, Vec<D>& acc, float& drho) {
  const PhaseProps& pa = mp.phase[a.phase];
  const PhaseProps& pb = b_is_fluid ? mp.phase[b.phase] : mp.wall;
  const bool same = b_is_fluid && a.phase == b.phase;
  const Vec<D> v_ab = a.vel - b.vel;
  const float vr = dot(v_ab, g.r);
  const float vol_b = pb.mass / b.rho;

  float bracket = (a.pressure + b.pressure) / (a.rho * b.rho);
  if constexpr (Viscosity::type == ViscosityType::kArtificial) {
    const float alpha = b_is_fluid ? 0.5f * (pa.alpha + pb.alpha) : pa.alpha;
    const float c = b_is_fluid ? 0.5f * (pa.eos.c0 + pb.eos.c0) : pa.eos.c0;
    bracket += ArtificialViscosity{alpha}.pi_ab(vr, g.r2, h, eta2, c, 0.5f * (a.rho + b.rho));
  }
  acc += (-pb.mass * bracket * g.fac) * g.r;
  if constexpr (has_laminar_term(Viscosity::type)) {
    const float mu_b = b_is_fluid ? pb.mu : pa.mu;
    const float mu_ab = 2.f * pa.mu * mu_b / (pa.mu + mu_b);
    acc += (pb.mass * 2.f * mu_ab * g.r2 * g.fac / (a.rho * b.rho * (g.r2 + eta2))) * v_visc;
  }
  if ((same || !b_is_fluid) && pa.cohesion != 0.f) acc += (pa.cohesion * a.rho * vol_b * g.fac) * g.r;

  float d = a.rho * vol_b * vr * g.fac;
  if constexpr (Diffusion::type == DensityDiffusionType::kMolteni) {
    if (same) d += pb.mass * mp.diffusion[a.phase].term(b.rho - a.rho, g.r2, g.fac, b.rho, eta2);
  } else if constexpr (Diffusion::type == DensityDiffusionType::kFourtakas) {
    if (same) d += pb.mass * mp.diffusion[a.phase].term(b.rho - a.rho, g.r, g.r2, g.fac, b.rho, eta2);
  }
  drho += d;
}

// A wall particle w and a fluid neighbour f, two phases: the volume-form continuity.
template <class Diffusion, int D>
SPH_HD float multiphase_boundary_pair(const MultiphaseParams<Diffusion>& mp, float fac, const Vec<D>& r_ab,
                                      const Vec<D>& v_ab, float rho_w, float rho_f, int phase_f) {
  return rho_w * (mp.phase[phase_f].mass / rho_f) * dot(v_ab, r_ab) * fac;
}

}  // namespace sph
