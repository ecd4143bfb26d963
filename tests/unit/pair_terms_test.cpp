// The pair law: action and reaction, viscosity signs, density diffusion smoothing.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/physics/fluid_interaction.hpp"

namespace {

using F2 = sph::Features<2, sph::WendlandC2Kernel<2>, sph::ArtificialViscosity, sph::MolteniDensityDiffusion>;
using L2 = sph::Features<2, sph::CubicSplineKernel<2>, sph::LaminarViscosity, sph::NoDensityDiffusion>;

template <class F>
sph::PairParams<F> params(float h) {
  sph::PairParams<F> p{typename F::Kernel(h), {}, {}, h, 0.01f * h * h, 20.f, 0.1f};
  if constexpr (F::Viscosity::type == sph::ViscosityType::kArtificial) p.viscosity.alpha = 0.1f;
  else p.viscosity.nu = 1e-3f;
  if constexpr (F::Diffusion::type == sph::DensityDiffusionType::kMolteni) p.diffusion.delta_h_c0_2 = 2 * 0.1f * h * 20.f;
  return p;
}

template <class F>
void action_reaction() {
  const auto p = params<F>(0.02f);
  sph::Vec<2> r{{0.011f, -0.007f}};
  sph::ParticleState<2> a{{{0.3f, -0.1f}}, 1003.f, 420.f};
  sph::ParticleState<2> b{{{-0.2f, 0.4f}}, 998.f, -35.f};
  sph::FluidAccumulator<2> fa, fb;
  const float r2 = sph::dot(r, r);
  sph::fluid_pair<F>(p, r, r2, a, b, true, fa);
  sph::fluid_pair<F>(p, -1.f * r, r2, b, a, true, fb);
  // m_a a_a = -m_b a_b with equal masses.
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(fa.acc[d], -fb.acc[d], 1e-5f * std::abs(fa.acc[d]) + 1e-7f);
  EXPECT_FLOAT_EQ(fa.visc_max, fb.visc_max);
}

TEST(FluidPair, ActionReactionArtificial) { action_reaction<F2>(); }
TEST(FluidPair, ActionReactionLaminar) { action_reaction<L2>(); }

TEST(FluidPair, PressureRepels) {
  auto p = params<L2>(0.02f);
  p.viscosity.nu = 0;
  sph::Vec<2> r{{0.01f, 0.f}};  // a is to the right of b
  sph::ParticleState<2> a{{{0, 0}}, 1000.f, 1000.f}, b = a;
  sph::FluidAccumulator<2> fa;
  sph::fluid_pair<L2>(p, r, 1e-4f, a, b, true, fa);
  EXPECT_GT(fa.acc[0], 0.f);
  EXPECT_FLOAT_EQ(fa.acc[1], 0.f);
}

TEST(FluidPair, ArtificialViscosityOnlyWhenApproaching) {
  sph::ArtificialViscosity v{0.1f};
  EXPECT_EQ(v.pi_ab(+1.f, 1e-4f, 0.02f, 4e-6f, 20.f, 1000.f), 0.f);
  EXPECT_GT(v.pi_ab(-1.f, 1e-4f, 0.02f, 4e-6f, 20.f, 1000.f), 0.f);  // Π > 0 adds to repulsion
}

TEST(FluidPair, LaminarViscosityDragsTowardsNeighbour) {
  auto p = params<L2>(0.02f);
  sph::Vec<2> r{{0.f, 0.01f}};
  sph::ParticleState<2> a{{{0.f, 0.f}}, 1000.f, 0.f}, b{{{1.f, 0.f}}, 1000.f, 0.f};
  sph::FluidAccumulator<2> fa;
  sph::fluid_pair<L2>(p, r, 1e-4f, a, b, true, fa);
  EXPECT_GT(fa.acc[0], 0.f);  // a is dragged along b's velocity
}

TEST(DensityDiffusion, RaisesTheLighterParticle) {
  const auto p = params<F2>(0.02f);
  sph::Vec<2> r{{0.01f, 0.f}};
  sph::ParticleState<2> a{{{0, 0}}, 1000.f, 0.f}, b{{{0, 0}}, 1010.f, 0.f};
  sph::FluidAccumulator<2> fa, fb;
  sph::fluid_pair<F2>(p, r, 1e-4f, a, b, true, fa);
  sph::fluid_pair<F2>(p, -1.f * r, 1e-4f, b, a, true, fb);
  EXPECT_GT(fa.drho, 0.f);
  EXPECT_LT(fb.drho, 0.f);
  EXPECT_NEAR(fa.drho * b.rho, -fb.drho * a.rho, 1e-3f * std::abs(fa.drho * b.rho));  // mass-weighted symmetry
}

TEST(DensityDiffusion, FourtakasIgnoresHydrostaticGradient) {
  using FF = sph::Features<2, sph::WendlandC2Kernel<2>, sph::ArtificialViscosity, sph::FourtakasDensityDiffusion<2>>;
  sph::PairParams<FF> p{sph::WendlandC2Kernel<2>(0.02f), {0.1f}, {}, 0.02f, 4e-6f, 20.f, 0.1f};
  const sph::TaitEos eos(1000.f, 20.f, 7.f);
  p.diffusion.delta_h_c0_2 = 2 * 0.1f * 0.02f * 20.f;
  p.diffusion.rho0 = 1000.f;
  p.diffusion.inv_gamma = 1.f / 7.f;
  p.diffusion.minus_rho0_g_over_b[0] = 0;
  p.diffusion.minus_rho0_g_over_b[1] = -1000.f * -9.81f / eos.b;
  // a at the free surface, b 0.02 m below it with exactly the hydrostatic density there: the
  // dynamic difference Fourtakas diffuses is zero (to the second-order expansion).
  const double B = eos.b, dP = 1000.0 * 9.81 * 0.02;
  const double drho_exact = 1000.0 * (std::pow(1 + dP / B, 1 / 7.0) - 1);
  sph::Vec<2> r{{0.f, 0.02f}};
  EXPECT_NEAR(p.diffusion.hydrostatic_drho(r), drho_exact, 1e-5 * drho_exact);
  const float fac = p.kernel.grad_factor(0.02f);
  const float at_rest = p.diffusion.term(float(drho_exact), r, 4e-4f, fac, 1000.f, 4e-6f);
  const float molteni_would = p.diffusion.term(0.f, r, 4e-4f, fac, 1000.f, 4e-6f);
  EXPECT_LT(std::abs(at_rest), 1e-4f * std::abs(molteni_would));
}

}  // namespace
