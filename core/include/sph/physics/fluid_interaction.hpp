#pragma once
// The pair law of single-phase weakly-compressible SPH, written once for every backend
// (docs/architecture.md): a backend's loop finds pairs (a, b) with |r_ab| < 2h and calls these functions;
// they never loop and never touch memory beyond their arguments.
//
// Momentum (Monaghan 1992, with the minus sign Carvalho's (2021) eq. 9 lost):
//   dv_a/dt = -Σ_b m_b (P_a/ρ_a² + P_b/ρ_b² + Π_ab) ∇_a W_ab + laminar term + g
// Continuity: dρ_a/dt = Σ_b m_b v_ab·∇_a W_ab (+ density diffusion).
// Dynamic boundary particles (Crespo et al. 2007) take part as neighbours b with their own
// density and pressure; their own density obeys the continuity equation summed over fluid
// neighbours only (`boundary_fluid_pair`).
//
// No-slip for laminar viscosity (Adami, Hu & Adams 2012, eq. 22-23): a boundary particle w
// enters the viscous term with the extrapolated velocity v_w = 2 v_wall - ṽ_w, where
// ṽ_w = Σ_f v_f W_wf / Σ_f W_wf is the Shepard average of its fluid neighbours. The no-slip line then
// sits midway between the fluid and the first boundary layer, where the geometry puts the wall;
// with v_w = v_wall instead, the dynamic boundary slips by about one spacing (measured: the
// Poiseuille peak 27% high at 10 particles across). Pressure and continuity keep v_wall.
#include <type_traits>

#include "sph/physics/density_diffusion.hpp"
#include "sph/physics/eos.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/multiphase.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/shifting.hpp"
#include "sph/physics/sps.hpp"
#include "sph/physics/surface_tension.hpp"
#include "sph/physics/vec.hpp"
#include "sph/physics/viscosity.hpp"

namespace sph {

// The compile-time choice of terms of a scene (docs/architecture.md): one instantiation of every backend's
// interaction loop per combination a case can ask for. A single-phase scene without shifting
// compiles to exactly the loop it had before the two-phase terms existed.
template <int D, class KernelT, class ViscosityT, class DiffusionT, class PhaseModelT = SinglePhase,
          class ShiftingT = NoShifting>
struct Features {
  static constexpr int dim = D;
  using Kernel = KernelT;
  using Viscosity = ViscosityT;
  using Diffusion = DiffusionT;
  using PhaseModel = PhaseModelT;
  using Shifting = ShiftingT;
  static constexpr bool has_diffusion = DiffusionT::type != DensityDiffusionType::kNone;
  static constexpr bool laminar = has_laminar_term(ViscosityT::type);
  static constexpr bool sps = ViscosityT::type == ViscosityType::kLaminarSps;
  static constexpr bool multiphase = PhaseModelT::multiphase;
  static constexpr bool surface_tension = PhaseModelT::surface_tension;
  static constexpr bool shifting = ShiftingT::enabled;
  // Terms that need a pass over the neighbours before the force pass: Π (surface tension), τ (SPS).
  static constexpr bool prepass = surface_tension || sps;
};

struct NoMultiphase {};

// Constants of the pair law, built once per run from the case.
template <class F>
struct PairParams {
  typename F::Kernel kernel;
  typename F::Viscosity viscosity;
  typename F::Diffusion diffusion;
  float h;
  float eta2;     // 0.01 h²
  float c0;       // reference sound speed, m/s
  float mass;     // particle mass m_b, kg (one phase: all particles alike)
  typename F::Shifting shifting;
  std::conditional_t<F::multiphase, MultiphaseParams<typename F::Diffusion>, NoMultiphase> phases;
  float min_colour_grad;  // 1/m: |∇C| above it marks the interface (two phases)
};

// The pressure a particle shows its neighbours in the pair law: one phase, the case's EOS; two
// phases, the EOS of its phase (walls: theirs) plus the background pressure (multiphase.hpp).
template <class F>
SPH_HD float pair_pressure(const PairParams<F>& p, const TaitEos& eos, float rho, bool fluid, int phase) {
  if constexpr (F::multiphase) return fluid ? p.phases.pressure(rho, phase) : p.phases.wall_pressure(rho);
  else return eos.pressure(rho);
}

// What a particle gathers from its neighbours.
template <int D>
struct FluidAccumulator {
  Vec<D> acc = Vec<D>::zero();  // m/s², without the body force
  float drho = 0.f;             // kg/m³/s
  float visc_max = 0.f;         // max_b |h v_ab·r_ab/(r²+η²)|, m/s: the Δt_cv limit
};


// `b_visc_vel` is the velocity b shows to the viscous term: its own for fluid, the
// extrapolated no-slip velocity for a boundary particle under laminar viscosity.
template <class F>
SPH_HD void fluid_pair(const PairParams<F>& p, const Vec<F::dim>& r_ab, float r2,
                       const ParticleState<F::dim>& a, const ParticleState<F::dim>& b,
                       bool b_is_fluid, FluidAccumulator<F::dim>& out,
                       const Vec<F::dim>* b_visc_vel = nullptr) {
  constexpr int D = F::dim;
  const float r = sqrtf(r2);
  const float fac = p.kernel.grad_factor(r);  // ∇_a W_ab = r_ab fac
  const Vec<D> v_ab = a.vel - b.vel;
  const float vr = dot(v_ab, r_ab);

  const float mu = p.h * vr / (r2 + p.eta2);
  const float amu = mu < 0.f ? -mu : mu;
  out.visc_max = out.visc_max > amu ? out.visc_max : amu;

  float bracket = a.pressure / (a.rho * a.rho) + b.pressure / (b.rho * b.rho);
  if constexpr (F::Viscosity::type == ViscosityType::kArtificial) {
    bracket += p.viscosity.pi_ab(vr, r2, p.h, p.eta2, p.c0, 0.5f * (a.rho + b.rho));
  }
  out.acc += (-p.mass * bracket * fac) * r_ab;
  if constexpr (F::laminar) {
    const Vec<D> v_visc = b_visc_vel ? a.vel - *b_visc_vel : v_ab;
    out.acc += (p.mass * p.viscosity.coefficient(r2, fac, a.rho, b.rho, p.eta2)) * v_visc;
  }

  float drho = vr * fac;
  if constexpr (F::Diffusion::type == DensityDiffusionType::kMolteni) {
    drho += p.diffusion.term(b.rho - a.rho, r2, fac, b.rho, p.eta2);
  } else if constexpr (F::Diffusion::type == DensityDiffusionType::kFourtakas) {
    if (b_is_fluid) drho += p.diffusion.term(b.rho - a.rho, r_ab, r2, fac, b.rho, p.eta2);
  }
  out.drho += p.mass * drho;
}

// A dynamic boundary particle a and a fluid neighbour b: continuity only.
template <class F>
SPH_HD float boundary_fluid_pair(const PairParams<F>& p, const Vec<F::dim>& r_ab, float r2,
                                 const Vec<F::dim>& v_ab) {
  const float fac = p.kernel.grad_factor(sqrtf(r2));
  return p.mass * dot(v_ab, r_ab) * fac;
}

// Adami et al. (2012) no-slip: what a boundary particle gathers from one fluid neighbour.
template <int D>
struct NoSlipAccumulator {
  Vec<D> vw = Vec<D>::zero();  // Σ_f v_f W_wf
  float w = 0.f;               // Σ_f W_wf
};

template <class F>
SPH_HD void no_slip_pair(const PairParams<F>& p, float r2, const Vec<F::dim>& v_f,
                         NoSlipAccumulator<F::dim>& acc) {
  const float w = p.kernel.value(sqrtf(r2));
  acc.vw += w * v_f;
  acc.w += w;
}

// v_w = 2 v_wall - ṽ_w; a boundary particle with no fluid neighbour keeps its wall velocity.
template <int D>
SPH_HD Vec<D> no_slip_velocity(const Vec<D>& v_wall, const NoSlipAccumulator<D>& acc) {
  if (acc.w <= 0.f) return v_wall;
  return 2.f * v_wall - (1.f / acc.w) * acc.vw;
}

// ---- The entry points the backends' loops call, whatever the scene's features. ----

struct NoShiftAccumulator {};

// Everything a fluid particle gathers from its neighbours.
template <class F>
struct FluidGather {
  FluidAccumulator<F::dim> base;
  std::conditional_t<F::shifting, ShiftAccumulator<F::dim>, NoShiftAccumulator> shift;
};

// Neighbour b of a fluid particle. `visc_vel`: what b shows the viscous term (a laminar wall's
// no-slip velocity), null for b's own velocity.
template <int D>
struct Neighbour {
  Vec<D> r;  // r_ab, m
  float r2;
  ParticleState<D> s;
  bool fluid;
  const Vec<D>* visc_vel = nullptr;
};

// m_b of neighbour b: one mass in a single-phase scene, the phase's (or the walls') in two.
template <class F>
SPH_HD float neighbour_mass(const PairParams<F>& p, bool b_is_fluid, int phase_b) {
  if constexpr (F::multiphase) {
    return b_is_fluid ? p.phases.phase[phase_b].mass : p.phases.wall.mass;
  } else {
    return p.mass;
  }
}

// Pressure, viscosity, cohesion, continuity and (if the scene shifts) the shifting gradients
// from neighbour b; surface tension is `capillary_pair`, called by loops that hold Π.
template <class F>
SPH_HD void gather_fluid_pair(const PairParams<F>& p, const ParticleState<F::dim>& a, const Neighbour<F::dim>& b,
                              FluidGather<F>& g) {
  constexpr int D = F::dim;
  if constexpr (!F::multiphase) {
    fluid_pair<F>(p, b.r, b.r2, a, b.s, b.fluid, g.base, b.visc_vel);
  } else {
    const float fac = p.kernel.grad_factor(sqrtf(b.r2));
    const Vec<D> v_ab = a.vel - b.s.vel;
    const float mu = p.h * dot(v_ab, b.r) / (b.r2 + p.eta2);
    const float amu = mu < 0.f ? -mu : mu;
    g.base.visc_max = g.base.visc_max > amu ? g.base.visc_max : amu;
    const Vec<D> v_visc = b.visc_vel ? a.vel - *b.visc_vel : v_ab;
    multiphase_pair(p.phases, p.viscosity, p.h, p.eta2, PairGeometry<D>{b.r, b.r2, fac}, a, b.s, b.fluid, v_visc,
                    g.base.acc, g.base.drho);
  }
  if constexpr (F::shifting) {
    const float fac = p.kernel.grad_factor(sqrtf(b.r2));
    const float vol_b = neighbour_mass(p, b.fluid, b.s.phase) / b.s.rho;
    const bool same = b.fluid && b.s.phase == a.phase;
    shift_pair<D>(p.shifting, vol_b, fac, b.r, b.r2, b.s.vel - a.vel, b.s.rho - a.rho, b.fluid, same, g.shift);
    if constexpr (F::multiphase) {
      if (b.fluid) colour_gradient_pair<D>(vol_b, fac, b.r, a.phase, b.s.phase, g.shift.colour);
    }
  }
}

// What a dynamic boundary particle w (density rho_w) gains from fluid neighbour f: dρ_w/dt.
template <class F>
SPH_HD float gather_boundary_pair(const PairParams<F>& p, const Vec<F::dim>& r_wf, float r2, const Vec<F::dim>& v_wf,
                                  float rho_w, float rho_f, int phase_f) {
  if constexpr (F::multiphase) {
    const float fac = p.kernel.grad_factor(sqrtf(r2));
    return multiphase_boundary_pair<typename F::Diffusion, F::dim>(p.phases, fac, r_wf, v_wf, rho_w, rho_f, phase_f);
  } else {
    return boundary_fluid_pair<F>(p, r_wf, r2, v_wf);
  }
}

// Surface tension: ∇C_a's share from fluid neighbour b (the pre-pass before the fluid pass).
template <class F>
SPH_HD void gather_colour_pair(const PairParams<F>& p, const Vec<F::dim>& r_ab, float r2, float rho_b, int phase_a,
                               int phase_b, Vec<F::dim>& grad) {
  if (phase_a == phase_b) return;
  const float fac = p.kernel.grad_factor(sqrtf(r2));
  colour_gradient_pair<F::dim>(p.phases.phase[phase_b].mass / rho_b, fac, r_ab, phase_a, phase_b, grad);
}

// Surface tension: the capillary acceleration from fluid neighbour b with tensors Π_a, Π_b.
template <class F>
SPH_HD Vec<F::dim> capillary_acceleration(const PairParams<F>& p, const SymTensor<F::dim>& pi_a,
                                          const SymTensor<F::dim>& pi_b, const Vec<F::dim>& r_ab, float r2,
                                          float rho_a, float rho_b, int phase_b) {
  const float fac = p.kernel.grad_factor(sqrtf(r2));
  return capillary_pair<F::dim>(pi_a, pi_b, p.phases.phase[phase_b].mass, rho_a, rho_b, fac, r_ab);
}

// ---- The pre-pass (surface tension's Π, SPS's τ): what a fluid particle gathers first. ----

template <int D>
struct PrepassAccumulator {
  Vec<D> colour = Vec<D>::zero();  // ∇C (surface tension)
  float grad_v[D][D] = {};         // ∇v (SPS)
};

// Fluid neighbour b's share (b's velocity, density and phase).
template <class F>
SPH_HD void gather_prepass_pair(const PairParams<F>& p, const Vec<F::dim>& r_ab, float r2, const ParticleState<F::dim>& a,
                                const ParticleState<F::dim>& b, PrepassAccumulator<F::dim>& acc) {
  const float fac = p.kernel.grad_factor(sqrtf(r2));
  const float vol_b = neighbour_mass(p, true, b.phase) / b.rho;
  if constexpr (F::surface_tension) colour_gradient_pair<F::dim>(vol_b, fac, r_ab, a.phase, b.phase, acc.colour);
  if constexpr (F::sps) velocity_gradient_pair<F::dim>(vol_b, fac, r_ab, b.vel - a.vel, acc.grad_v);
}

template <int D>
struct PrepassResult {
  SymTensor<D> tension = SymTensor<D>::zero();  // Π
  SymTensor<D> tau = SymTensor<D>::zero();      // τ
};

template <class F>
SPH_HD PrepassResult<F::dim> finish_prepass(const PairParams<F>& p, const PrepassAccumulator<F::dim>& acc, float rho_a) {
  PrepassResult<F::dim> r;
  if constexpr (F::surface_tension) r.tension = capillary_tensor<F::dim>(acc.colour, p.phases.sigma, p.min_colour_grad);
  if constexpr (F::sps) r.tau = sps_stress<F::dim>(acc.grad_v, rho_a, p.viscosity.smag, p.viscosity.blin);
  return r;
}

// SPS: the turbulence stress's acceleration from fluid neighbour b with stresses τ_a, τ_b.
template <class F>
SPH_HD Vec<F::dim> sps_acceleration(const PairParams<F>& p, const SymTensor<F::dim>& tau_a,
                                    const SymTensor<F::dim>& tau_b, const Vec<F::dim>& r_ab, float r2, float rho_a,
                                    float rho_b, int phase_b) {
  const float fac = p.kernel.grad_factor(sqrtf(r2));
  return sps_pair<F::dim>(tau_a, tau_b, neighbour_mass(p, true, phase_b), rho_a, rho_b, fac, r_ab);
}

// Surface tension's and SPS's share from neighbour b, given both ends' pre-pass results (each
// loop loads only the fields its scene computes). Fluid neighbours only; a pair with no Π at
// either end skips the capillary term.
template <class F>
SPH_HD void gather_prepass_terms(const PairParams<F>& p, const ParticleState<F::dim>& a, const Neighbour<F::dim>& b,
                                 const PrepassResult<F::dim>& ra, const PrepassResult<F::dim>& rb, FluidGather<F>& g) {
  if (!b.fluid) return;
  if constexpr (F::surface_tension) {
    if (!(ra.tension.is_zero() && rb.tension.is_zero()))
      g.base.acc += capillary_acceleration<F>(p, ra.tension, rb.tension, b.r, b.r2, a.rho, b.s.rho, b.s.phase);
  }
  if constexpr (F::sps) g.base.acc += sps_acceleration<F>(p, ra.tau, rb.tau, b.r, b.r2, a.rho, b.s.rho, b.s.phase);
}

}  // namespace sph
