// The two-phase terms (physics/multiphase.hpp, surface_tension.hpp, shifting.hpp): conservation,
// the single-phase limit, the interface viscosity mean, cohesion, the capillary tensor, shifting,
// and the exact two-phase channel profiles the validation cases use.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/analysis/exact_solutions.hpp"
#include "sph/model/config.hpp"
#include "sph/driver/run.hpp"
#include "sph/physics/fluid_interaction.hpp"
#include "sph/scene/scene_builder.hpp"

namespace {

using Lam1 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::LaminarViscosity, sph::NoDensityDiffusion>;
using Art1 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::ArtificialViscosity, sph::NoDensityDiffusion>;
using Lam2 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::LaminarViscosity, sph::NoDensityDiffusion,
                           sph::TwoPhase<false>>;
using Art2 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::ArtificialViscosity, sph::NoDensityDiffusion,
                           sph::TwoPhase<false>>;
using Shift1 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::ArtificialViscosity, sph::NoDensityDiffusion,
                             sph::SinglePhase, sph::LindShifting>;
using Shift2 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::ArtificialViscosity, sph::NoDensityDiffusion,
                             sph::TwoPhase<false>, sph::LindShifting>;

constexpr float kH = 0.02f;

template <class F>
sph::PairParams<F> params(float rho0_0, float rho0_1, float nu0, float nu1, float cohesion1 = 0.f) {
  sph::PairParams<F> p{typename F::Kernel(kH), {}, {}, kH, 0.01f * kH * kH, 20.f, 0.1f, {}, {}, 1e-4f / kH};
  if constexpr (F::Viscosity::type == sph::ViscosityType::kArtificial) p.viscosity.alpha = 0.1f;
  else p.viscosity.nu = nu0;
  if constexpr (F::multiphase) {
    const float rho0[2] = {rho0_0, rho0_1}, nu[2] = {nu0, nu1};
    for (int k = 0; k < 2; ++k) {
      p.phases.phase[k] = {sph::TaitEos(rho0[k], 20.f, 7.f), rho0[k] * 1e-4f, 0.1f, rho0[k] * nu[k], 0.f};
    }
    p.phases.phase[1].cohesion = cohesion1;
    p.phases.wall = p.phases.phase[0];
    p.phases.background = 0.f;
    p.phases.sigma = 0.f;
  }
  if constexpr (F::shifting) p.shifting = {2.f * kH, 1.5f, false, 1e-4f / kH};
  return p;
}

template <class F>
sph::FluidGather<F> gather(const sph::PairParams<F>& p, const sph::ParticleState<2>& a, const sph::ParticleState<2>& b,
                           const sph::Vec<2>& r, bool b_fluid = true) {
  sph::FluidGather<F> g;
  sph::Neighbour<2> n;
  n.r = r;
  n.r2 = sph::dot(r, r);
  n.s = b;
  n.fluid = b_fluid;
  sph::gather_fluid_pair<F>(p, a, n, g);
  return g;
}

// Momentum is exchanged, not created, across the interface: m_a a_a = -m_b a_b.
template <class F>
void conserves_momentum() {
  const auto p = params<F>(1000.f, 840.f, 1e-3f, 5e-3f);
  const sph::Vec<2> r{{0.011f, -0.007f}};
  const sph::ParticleState<2> a{{{0.3f, -0.1f}}, 1003.f, 420.f, 0};
  const sph::ParticleState<2> b{{{-0.2f, 0.4f}}, 845.f, 380.f, 1};
  const auto ga = gather<F>(p, a, b, r);
  const auto gb = gather<F>(p, b, a, -1.f * r);
  const float ma = p.phases.phase[0].mass, mb = p.phases.phase[1].mass;
  for (int d = 0; d < 2; ++d)
    EXPECT_NEAR(ma * ga.base.acc[d], -mb * gb.base.acc[d], 1e-5f * std::abs(ma * ga.base.acc[d]) + 1e-9f);
}
TEST(TwoPhasePair, ConservesMomentumLaminar) { conserves_momentum<Lam2>(); }
TEST(TwoPhasePair, ConservesMomentumArtificial) { conserves_momentum<Art2>(); }

// Two phases of the same fluid at ρ = ρ0 give the single-phase pair law (the two-phase viscous
// term uses μ = ρ0 ν, the single-phase one ν with the particles' ρ: they agree at ρ = ρ0).
template <class F2, class F1>
void single_phase_limit() {
  const auto p2 = params<F2>(1000.f, 1000.f, 1e-3f, 1e-3f);
  auto p1 = params<F1>(1000.f, 1000.f, 1e-3f, 1e-3f);
  p1.mass = p2.phases.phase[0].mass;
  const sph::Vec<2> r{{0.011f, -0.007f}};
  const sph::ParticleState<2> a{{{0.3f, -0.1f}}, 1000.f, 300.f, 0};
  sph::ParticleState<2> b{{{-0.2f, 0.4f}}, 1000.f, 280.f, 1};
  const auto g2 = gather<F2>(p2, a, b, r);
  b.phase = 0;
  const auto g1 = gather<F1>(p1, a, b, r);
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(g2.base.acc[d], g1.base.acc[d], 1e-5f * std::abs(g1.base.acc[d]));
  EXPECT_NEAR(g2.base.drho, g1.base.drho, 1e-5f * std::abs(g1.base.drho));
}
TEST(TwoPhasePair, SinglePhaseLimitLaminar) { single_phase_limit<Lam2, Lam1>(); }
TEST(TwoPhasePair, SinglePhaseLimitArtificial) { single_phase_limit<Art2, Art1>(); }

// Across the interface the viscous coupling uses the harmonic mean of μ: a pair of μ1 and μ2
// drags exactly as a pair of two fluids of viscosity 2μ1μ2/(μ1+μ2) would.
TEST(TwoPhasePair, InterfaceViscosityIsTheHarmonicMean) {
  const float mu1 = 1e-3f * 1000.f, mu2 = 1e-2f * 1000.f, mean = 2 * mu1 * mu2 / (mu1 + mu2);
  const auto mixed = params<Lam2>(1000.f, 1000.f, mu1 / 1000.f, mu2 / 1000.f);
  const auto same = params<Lam2>(1000.f, 1000.f, mean / 1000.f, mean / 1000.f);
  const sph::Vec<2> r{{0.f, 0.01f}};
  const sph::ParticleState<2> a{{{0.f, 0.f}}, 1000.f, 0.f, 0}, b{{{1.f, 0.f}}, 1000.f, 0.f, 1};
  sph::ParticleState<2> b0 = b;
  b0.phase = 0;
  EXPECT_NEAR(gather<Lam2>(mixed, a, b, r).base.acc[0], gather<Lam2>(same, a, b0, r).base.acc[0],
              1e-5f * std::abs(gather<Lam2>(same, a, b0, r).base.acc[0]));
  EXPECT_GT(gather<Lam2>(mixed, a, b, r).base.acc[0], 0.f);  // dragged towards b's velocity
}

// Volume-form continuity: the relative rate dρ/ρ depends on the neighbour's volume, not its
// density, so the density jump at the interface is not smeared.
TEST(TwoPhasePair, ContinuityUsesVolumes) {
  const auto p = params<Lam2>(1000.f, 1.2f, 1e-6f, 1.5e-5f);
  const sph::Vec<2> r{{0.01f, 0.f}};
  const sph::ParticleState<2> water{{{-0.1f, 0.f}}, 1000.f, 0.f, 0}, air{{{0.1f, 0.f}}, 1.2f, 0.f, 1};
  const float rate_w = gather<Lam2>(p, water, air, r).base.drho / water.rho;
  const float rate_a = gather<Lam2>(p, air, water, -1.f * r).base.drho / air.rho;
  // Both see the same volume exchange (equal lattice volumes), so the same relative rate.
  EXPECT_NEAR(rate_w, rate_a, 1e-4f * std::abs(rate_w));
  EXPECT_GT(rate_w, 0.f);  // a (right of b) moves left, b right: approaching, both compress
}

// Cohesion pulls a particle of the lighter phase towards its own phase, and only there.
TEST(TwoPhasePair, CohesionActsWithinTheLightPhase) {
  const float coh = 2.f * 1.5f * 9.81f * 0.1f / 1.2f;
  const auto with = params<Art2>(1000.f, 1.2f, 0.f, 0.f, coh);
  const auto without = params<Art2>(1000.f, 1.2f, 0.f, 0.f, 0.f);
  const sph::Vec<2> r{{0.01f, 0.f}};  // a to the right of b
  const sph::ParticleState<2> a{{{0.f, 0.f}}, 1.2f, 0.f, 1}, b_air{{{0.f, 0.f}}, 1.2f, 0.f, 1},
      b_water{{{0.f, 0.f}}, 1000.f, 0.f, 0};
  EXPECT_LT(gather<Art2>(with, a, b_air, r).base.acc[0], gather<Art2>(without, a, b_air, r).base.acc[0]);
  EXPECT_FLOAT_EQ(gather<Art2>(with, a, b_water, r).base.acc[0], gather<Art2>(without, a, b_water, r).base.acc[0]);
  const sph::ParticleState<2> w{{{0.f, 0.f}}, 1000.f, 0.f, 0};
  EXPECT_FLOAT_EQ(gather<Art2>(with, w, b_water, r).base.acc[0], gather<Art2>(without, w, b_water, r).base.acc[0]);
}

// Π = σ(|∇C|²/d I - ∇C⊗∇C)/|∇C|: traceless, σ|∇C|(1/2, -1/2) on and across a normal along y.
TEST(SurfaceTension, CapillaryTensor) {
  const sph::Vec<2> g{{0.f, 50.f}};
  const auto t = sph::capillary_tensor<2>(g, 0.07f, 1e-3f);
  EXPECT_NEAR(t(0, 0), 0.07f * 50.f * 0.5f, 1e-5f);
  EXPECT_NEAR(t(1, 1), -0.07f * 50.f * 0.5f, 1e-5f);
  EXPECT_NEAR(t(0, 1), 0.f, 1e-7f);
  EXPECT_TRUE(sph::capillary_tensor<2>(sph::Vec<2>::zero(), 0.07f, 1e-3f).is_zero());
  const sph::Vec<3> g3{{3.f, -4.f, 12.f}};
  const auto t3 = sph::capillary_tensor<3>(g3, 1.f, 1e-3f);
  EXPECT_NEAR(t3(0, 0) + t3(1, 1) + t3(2, 2), 0.f, 1e-5f);
  EXPECT_FLOAT_EQ(t3(0, 2), t3(2, 0));
}

// The capillary divergence is exact for a uniform Π: two neighbours with the same tensor give no
// force, however the particles lie (the symmetric form would give 2Π·Σ V_b ∇W ≠ 0 here).
TEST(SurfaceTension, CapillaryForceVanishesForUniformTensor) {
  const auto t = sph::capillary_tensor<2>(sph::Vec<2>{{0.f, 50.f}}, 0.07f, 1e-3f);
  const sph::Vec<2> a = sph::capillary_pair<2>(t, t, 1e-4f, 1000.f, 1000.f, -100.f, sph::Vec<2>{{3e-4f, 1e-4f}});
  EXPECT_FLOAT_EQ(a[0], 0.f);
  EXPECT_FLOAT_EQ(a[1], 0.f);
  // Π_b larger along x (b to the left of a): the tension pulls a towards b.
  const auto tb = sph::capillary_tensor<2>(sph::Vec<2>{{0.f, 100.f}}, 0.07f, 1e-3f);
  EXPECT_LT(sph::capillary_pair<2>(t, tb, 1e-4f, 1000.f, 1000.f, -100.f, sph::Vec<2>{{3e-4f, 0.f}})[0], 0.f);
}

TEST(SurfaceTension, ColourGradientOnlyAcrossPhases) {
  sph::Vec<2> g = sph::Vec<2>::zero();
  sph::colour_gradient_pair<2>(1e-4f, -100.f, sph::Vec<2>{{0.f, -0.01f}}, 0, 0, g);
  EXPECT_FLOAT_EQ(g[1], 0.f);
  sph::colour_gradient_pair<2>(1e-4f, -100.f, sph::Vec<2>{{0.f, -0.01f}}, 0, 1, g);
  EXPECT_GT(g[1], 0.f);  // phase 1 above (r_ab points down): ∇C points up, towards it
}

TEST(SurfaceTension, CapillaryTimeStep) {
  // 0.25 sqrt(ρ̄ h³ / (2π σ))
  EXPECT_NEAR(sph::capillary_dt(1000, 1e-3, 0.072), 0.25 * std::sqrt(1000 * 1e-9 / (2 * M_PI * 0.072)), 1e-12);
}

// Shifting moves a particle away from its neighbours, not at a free surface, and along an
// interface only.
TEST(Shifting, MovesAwayFromCrowding) {
  sph::LindShifting s{2.f * kH, 1.5f, false, 1e-4f / kH};
  sph::ShiftAccumulator<2> acc;
  acc.grad_c = sph::Vec<2>{{10.f, 0.f}};  // more particles to the +x side
  acc.div_r = 2.f;
  const auto r = sph::shift_rate<2>(s, acc, sph::Vec<2>{{0.f, 1.f}});
  EXPECT_LT(r.dr[0], 0.f);
  EXPECT_FLOAT_EQ(r.dr[1], 0.f);
  acc.div_r = 1.0f;  // a free surface
  EXPECT_FLOAT_EQ(sph::shift_rate<2>(s, acc, sph::Vec<2>{{0.f, 1.f}}).dr[0], 0.f);
  acc.div_r = 2.f;
  acc.colour = sph::Vec<2>{{5.f, 0.f}};  // an interface normal along x: no shift across it
  EXPECT_NEAR(sph::shift_rate<2>(s, acc, sph::Vec<2>{{0.f, 1.f}}).dr[0], 0.f, 1e-6f);
  acc.grad_c = sph::Vec<2>{{10.f, 10.f}};
  const auto along = sph::shift_rate<2>(s, acc, sph::Vec<2>{{0.f, 1.f}});
  EXPECT_NEAR(along.dr[0], 0.f, 1e-6f);
  EXPECT_LT(along.dr[1], 0.f);
}

TEST(Shifting, PairAccumulatesConcentrationGradientTowardsNeighbours) {
  const auto p = params<Shift1>(1000.f, 1000.f, 0, 0);
  const sph::ParticleState<2> a{{{0.f, 0.f}}, 1000.f, 0.f}, b = a;
  const auto g = gather<Shift1>(p, a, b, sph::Vec<2>{{-0.01f, 0.f}});  // b at +x
  EXPECT_GT(g.shift.grad_c[0], 0.f);
  EXPECT_GT(g.shift.div_r, 0.f);
  const auto p2 = params<Shift2>(1000.f, 840.f, 0, 0);
  sph::ParticleState<2> b1 = b;
  b1.phase = 1;
  b1.rho = 840.f;
  const auto g2 = gather<Shift2>(p2, a, b1, sph::Vec<2>{{-0.01f, 0.f}});
  EXPECT_GT(g2.shift.colour[0], 0.f);          // the other phase is at +x
  EXPECT_FLOAT_EQ(g2.shift.grad_rho[0], 0.f);  // density gradients stay within a phase
}

TEST(ExactTwoPhase, PoiseuilleReducesToOnePhaseAndKeepsStressContinuous) {
  const double H = 1e-3, g = 1e-3, nu = 1e-6;
  for (double y : {0.1e-3, 0.5e-3, 0.77e-3})
    EXPECT_NEAR(sph::exact::two_phase_poiseuille_velocity(y, H, 0.4e-3, g, 1000, 1e-3, 1000, 1e-3),
                g / (2 * nu) * y * (H - y), 1e-12);
  const double h1 = 0.5e-3, mu1 = 1e-3, mu2 = 1e-2, e = 1e-9;
  auto u = [&](double y) { return sph::exact::two_phase_poiseuille_velocity(y, H, h1, g, 1000, mu1, 800, mu2); };
  EXPECT_NEAR(u(h1 - e), u(h1 + e), 1e-9);  // the slope puts them 2e-10 apart; u(h1) = 2e-5
  // One-sided differences over 1e-7 m: their curvature error is u''·1e-7/2 ~ 1e-4 of the stress.
  const double tau1 = mu1 * (u(h1) - u(h1 - 1e-7)) / 1e-7, tau2 = mu2 * (u(h1 + 1e-7) - u(h1)) / 1e-7;
  EXPECT_NEAR(tau1, tau2, 1e-3 * std::abs(tau1));
  EXPECT_NEAR(u(0), 0, 1e-15);
  EXPECT_NEAR(u(H), 0, 1e-15);
}

TEST(ExactTwoPhase, CouetteIsContinuousWithTheSeedsSlopes) {
  const double H = 1e-3, h1 = 0.5e-3, V = 1e-3, mu1 = 0.5e-3, mu2 = 2e-3;
  auto u = [&](double y) { return sph::exact::two_phase_couette_velocity(y, H, h1, V, mu1, mu2); };
  EXPECT_NEAR(u(0), 0, 1e-15);
  EXPECT_NEAR(u(H), V, 1e-15);
  EXPECT_NEAR(u(h1), V * mu2 * h1 / (mu2 * h1 + mu1 * (H - h1)), 1e-15);
  // The stress μ du/dy is the same in both layers.
  EXPECT_NEAR(mu1 * u(0.25e-3) / 0.25e-3, mu2 * (u(H) - u(h1)) / (H - h1), 1e-12);
}

// Stacked layers start in hydrostatic balance: a water particle under oil carries the weight of
// both layers above it.
TEST(TwoPhaseScene, StackedLayersStartHydrostatic) {
  sph::SimulationConfig c;
  c.dims = 2;
  c.dp = 0.01;
  c.coefh = 1.2;
  c.gravity = {0, -9.81, 0};
  c.phases = {{"water", 998, 20, 7, 0.1, 0}, {"oil", 840, 20, 7, 0.1, 0}};
  sph::FluidBlock water_block, oil;
  water_block.box = {{0, 0, 0}, {0.1, 0.2, 0}};
  oil.box = {{0, 0.2, 0}, {0.1, 0.4, 0}};
  oil.phase = 1;
  c.fluid = {water_block, oil};
  const auto scene = sph::build_scene(c, 0.017, std::vector<double>{20, 20});
  const sph::TaitEos water(998.f, 20.f, 7.f);
  bool found = false;
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (std::abs(scene.pos[i][1] - 0.005) < 1e-9 && std::abs(scene.pos[i][0] - 0.005) < 1e-9) {
      const double p = 998 * 9.81 * 0.195 + 840 * 9.81 * 0.2;
      EXPECT_NEAR(scene.rho[i], water.density(float(p)), 1e-3);
      EXPECT_EQ(scene.phase[i], 0);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace

#include "../common/test_scenes.hpp"

namespace {

// A periodic two-phase box without walls or gravity: the pair terms (pressure, viscosity, SPS
// stress, cohesion) exchange momentum in equal and opposite amounts, so twenty steps keep the
// total momentum; with shifting the particles move but nothing breaks.
TEST(TwoPhaseSolver, ConservesMomentumWithoutWallsOrGravity) {
  for (auto visc : {sph::ViscosityType::kArtificial, sph::ViscosityType::kLaminar, sph::ViscosityType::kLaminarSps}) {
    const int laminar = int(visc);
    sph::SimulationConfig c = sph::test::random_two_phase_config(2);
    c.gravity = {0, 0, 0};
    c.viscosity = visc;
    c.max_density_error = 0.5;
    // Surface tension's divergence is the difference form (physics/surface_tension.hpp), exact for
    // a uniform Π and not pairwise antisymmetric: every other term must conserve momentum exactly.
    c.multiphase.surface_tension = 0;
    sph::InitialParticles scene = sph::test::random_two_phase_scene(c, 5);
    for (std::size_t i = 0; i < scene.size(); ++i) {  // no walls
      if (scene.kind[i] == 0) {
        scene.kind[i] = 1;
        scene.body[i] = 0;
        scene.phase[i] = 0;
        scene.vel[i] = {0.1, 0, 0};
      }
    }
    scene.motions.clear();
    const sph::ResolvedParams prm = sph::resolve_params(c, scene);
    auto s = sph::make_cpu_solver(c, prm, scene);
    const auto d0 = s->diagnostics();
    for (int k = 0; k < 20; ++k) ASSERT_FALSE(s->step(1e9).failure);
    const auto d1 = s->diagnostics();
    double scale = 0;
    for (int d = 0; d < 2; ++d) scale += std::abs(d0.momentum[d]);
    for (int d = 0; d < 2; ++d) EXPECT_NEAR(d1.momentum[d], d0.momentum[d], 1e-5 * scale + 1e-9) << laminar;
    EXPECT_DOUBLE_EQ(d1.mass, d0.mass);
  }
}

}  // namespace

namespace {

// The SPS stress of a simple shear u = γ̇ y: S_xy = γ̇/2, |S| = γ̇, ν_t = (C_s Δ)² γ̇,
// τ_xy = 2 ρ ν_t S_xy, τ_xx = τ_yy = -(2/3) C_I Δ² ρ γ̇² (no trace in S).
TEST(Sps, ShearStress) {
  const float gamma = 10.f, rho = 1000.f, cs = 0.12f, ci = 0.0066f, dp = 1e-3f;
  const float smag = cs * cs * dp * dp, blin = 2.f / 3.f * ci * dp * dp;
  const float grad[2][2] = {{0.f, gamma}, {0.f, 0.f}};
  const auto t = sph::sps_stress<2>(grad, rho, smag, blin);
  const float nu_t = smag * gamma;
  EXPECT_NEAR(t(0, 1), 2.f * rho * nu_t * 0.5f * gamma, 1e-6f);
  EXPECT_NEAR(t(0, 0), -rho * blin * gamma * gamma, 1e-9f);
  EXPECT_FLOAT_EQ(t(0, 0), t(1, 1));
  // A rigid rotation has no strain: no stress.
  const float rot[2][2] = {{0.f, gamma}, {-gamma, 0.f}};
  EXPECT_TRUE(sph::sps_stress<2>(rot, rho, smag, blin).is_zero());
}

}  // namespace
