// Validation: the reference cases of cases/ run as a user runs them (case file → spec → engine),
// at a coarse spacing for CI (SPH_FINE=0) or the finer one of docs/validation.md (SPH_FINE=1),
// and compared with exact or published answers. Each tolerance is the one the coarse run earned,
// with a margin of about 1.4× over the measured error (docs/validation.md has the figures).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sph/driver/run.hpp"
#include "sph/caselib/case_file.hpp"

#ifndef SPH_CASES_DIR
#error "SPH_CASES_DIR must name the cases/ folder"
#endif
#ifndef SPH_FINE
#define SPH_FINE 0
#endif

namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

// SPH_TEST_DEVICE=cuda runs the cases on the GPU (the `gpu` label registers them so).
sph::DeviceChoice test_device() {
  const char* d = std::getenv("SPH_TEST_DEVICE");
  return d && std::string(d) == "cuda" ? sph::DeviceChoice::kCuda : sph::DeviceChoice::kCpu;
}

#define SKIP_IF_NO_DEVICE() \
  if (test_device() == sph::DeviceChoice::kCuda && !sph::cuda_available()) GTEST_SKIP() << "no CUDA GPU visible"

// The cases/ folder: the source tree's, or SPH_CASES_DIR at run time (a binary carried to another
// machine, as bench/run.sh does, finds the checkout there).
std::string cases_dir() {
  const char* d = std::getenv("SPH_CASES_DIR");
  return d && *d ? d : SPH_CASES_DIR;
}

sph::RunSummary run_case_file(const std::string& file, const Overrides& sets) {
  auto spec = sph::caselib::load_case_file(cases_dir() + "/" + file);
  for (const auto& [k, v] : sets) sph::caselib::set_field(spec, k, v);
  const sph::SimulationConfig cfg = sph::caselib::to_config(spec);
  sph::RunOptions opt;
  opt.device = test_device();
  opt.out_dir = (std::filesystem::temp_directory_path() / ("sph_validation_" + cfg.name)).string();
  const sph::RunSummary s = sph::run_case(cfg, opt);
  std::printf(
      "[validation] %s on %s: dp %g, %zu particles (%zu fluid), %ld steps, wall %.2f s, status "
      "%s\n",
      file.c_str(), s.device.c_str(), cfg.dp, s.particles, s.fluid_particles, s.steps, s.wall_s,
      sph::run_status_name(s.status));
  for (const auto& [k, v] : s.errors) std::printf("[validation]   %s = %.6g\n", k.c_str(), v);
  return s;
}

double err(const sph::RunSummary& s, const std::string& key) {
  const auto it = s.errors.find(key);
  if (it == s.errors.end()) ADD_FAILURE() << "no error named " << key;
  return it == s.errors.end() ? 1e300 : it->second;
}

// Still water: pressure against ρ g (H - y), relative L2 over all fluid particles after 1.5 s.
// Coarse (dp 0.02, 25 layers): measured 0.021 (L2), 0.030 (max/ρgH).
TEST(Validation, Hydrostatic2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("hydrostatic_2d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "0.02"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "pressure_rel_l2"), SPH_FINE ? 0.02 : 0.03);
  EXPECT_LT(err(s, "pressure_max_abs_over_rho_g_H"), SPH_FINE ? 0.03 : 0.045);
}

// The same in 3D, a 0.3 m cube of water after 1 s. Coarse (dp 0.02, 15 layers): measured
// 0.023 (L2), 0.025 (max/ρgH).
TEST(Validation, Hydrostatic3D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("hydrostatic_3d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "0.02"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "pressure_rel_l2"), 0.033);
  EXPECT_LT(err(s, "pressure_max_abs_over_rho_g_H"), 0.036);
}

// Start-up Poiseuille (Morris et al. 1997), relative L2 of u over all fluid particles at
// t = 0.0225, 0.045, 0.1125, 0.5 s; the largest is checked. Coarse (dp 5e-5, 20 across):
// measured 0.0245. The floor near 2% comes from the η² = 0.01h² regularisation of the laminar
// term, which lowers the effective viscosity by about that much at every resolution.
TEST(Validation, Poiseuille2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("poiseuille_2d.yaml", SPH_FINE ? Overrides{{"particle_spacing", "2.5e-5"}} : Overrides{});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "velocity_rel_l2_max"), 0.035);
  EXPECT_LT(err(s, "velocity_rel_l2_t0.0225"), 0.03);
}

// Start-up Couette with a sliding plate: series solution at t = 0.05, 0.2, 1 s.
// Coarse (dp 1e-4, 10 across): measured 0.0253 (t = 0.05), 0.0013 (t = 1, steady).
TEST(Validation, Couette2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("couette_2d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "1e-4"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "velocity_rel_l2_max"), 0.036);
  EXPECT_LT(err(s, "velocity_rel_l2_t1"), 0.002);
}

// Dam break: front against Koshizuka & Oka (1996) at 12 times up to t = 0.64 s (before the
// wall impact). Like every WCSPH code without a gate model, the front runs ahead of the
// experiment after t ≈ 0.2 s (DualSPHysics 5.4 on the same case: mean 0.25 m over 14 points).
// Coarse (dp 0.02): measured mean 0.223 m, max 0.284 m.
TEST(Validation, DamBreak2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("dam_break_2d.yaml", SPH_FINE ? Overrides{{"time.end_time", "0.67"}}
                                                             : Overrides{{"particle_spacing", "0.02"}, {"time.end_time", "0.67"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_EQ(err(s, "front_points"), 12);
  EXPECT_LT(err(s, "front_mean_abs_error_m"), 0.3);
  EXPECT_LT(err(s, "front_max_abs_error_m"), 0.4);
  EXPECT_NEAR(err(s, "front_x_t0.09203"), 1.128, 0.06);  // the first point, before the spreading
}

// ---- Two phases ----

// Carvalho's (2021) two-phase Couette (§4.1, Table 1) at the seed's dp = 5e-5 (20 particles across):
// steady profile at t = 3 s, relative L2 of u over all fluid particles. The issue asks < 1%;
// measured 0.0018 with the harmonic interface mean (0.0141 with the arithmetic one). The seed's
// %RMSE over the 21 particles nearest x = L/2 is printed beside its 1.94e-5 (DualSPHysics 4.0)
// and Alvarado-Rodríguez et al.'s ~1e-6: measured 1.3e-4.
TEST(Validation, CouetteTwoPhase2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("couette_two_phase_2d.yaml", SPH_FINE ? Overrides{{"particle_spacing", "2.5e-5"}} : Overrides{});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "velocity_rel_l2"), 0.0026);
  EXPECT_LT(err(s, "seed_percent_rmse"), 2e-4);
}

// Two-phase plane Poiseuille at a viscosity ratio of 10 against the steady piecewise-parabolic
// profile. Coarse (dp 1e-4, 5 particles per layer): measured 0.087; fine (dp 5e-5): 0.031. The
// error sits at the interface, where a pair straddling it unevenly sees the equal-weight harmonic
// mean (docs/physics.md).
TEST(Validation, PoiseuilleTwoPhase2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("poiseuille_two_phase_2d.yaml",
                               SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "1e-4"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "velocity_rel_l2"), SPH_FINE ? 0.044 : 0.12);
}

// Oil (840) over water (998) at rest: pressure against the weight of the layers after 1.5 s,
// and the spurious velocities, bounded by 2% of sqrt(g H) = 0.04 m/s. Coarse (dp 0.02): measured
// 0.020 (L2), 0.025 (max), 0.0057 m/s; fine (dp 0.01): 0.019, 0.026, 0.016 m/s.
TEST(Validation, LayersOilWater2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("layers_oil_water_2d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "0.02"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "pressure_rel_l2"), 0.028);
  EXPECT_LT(err(s, "pressure_max_abs_over_rho_g_H"), 0.037);
  EXPECT_LT(err(s, "velocity_max_m_s"), 0.04);
}

// Air (1.2) over water (1000) in a closed tank, density ratio 1:833. Coarse (dp 0.02): measured
// 0.041 (L2), 0.033 (max), 0.045 m/s; fine (dp 0.01): 0.016, 0.020, 0.011 m/s. Spurious velocity
// bound: 3% of sqrt(g H) = 0.06 m/s.
TEST(Validation, LayersAirWater2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("layers_air_water_2d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "0.02"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "pressure_rel_l2"), SPH_FINE ? 0.023 : 0.057);
  EXPECT_LT(err(s, "pressure_max_abs_over_rho_g_H"), SPH_FINE ? 0.028 : 0.046);
  EXPECT_LT(err(s, "velocity_max_m_s"), 0.06);
}

// A 2D drop at rest: the pressure jump against Laplace's σ/R within 5% at two radii, 2.5 and
// 1.5 mm. Coarse (dp 2.5e-4: R/10 and R/6): measured 0.037 and 0.017, spurious velocities
// 1.1e-3 m/s; fine (dp 1.25e-4): 0.0024 at R = 2.5 mm, 5.6e-4 m/s.
TEST(Validation, Droplet2D) {
  SKIP_IF_NO_DEVICE();
  for (const char* radius : {"0.0025", "0.0015"}) {
    Overrides o{{"fluid_blocks[0].sphere.radius", radius}, {"fluid_blocks[1].sphere.radius", radius}};
    if (!SPH_FINE) o.push_back({"particle_spacing", "2.5e-4"});
    const auto s = run_case_file("droplet_2d.yaml", o);
    ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
    EXPECT_LT(err(s, "laplace_rel_error"), 0.05) << "R = " << radius;
    EXPECT_LT(err(s, "velocity_max_m_s"), 2e-3) << "R = " << radius;
  }
}

// A static drop's spurious currents (the largest speed, R = 2.5 mm, 8 capillary times
// sqrt(rho R^3 / sigma) = 0.015 s at t = 0.12 s) fall as the spacing halves: R/10 then R/20 (and
// R/40 with SPH_FINE). A surface-tension model whose parasitic flow does not fall with resolution
// is not converging. Measured (CPU, 2 threads): 1.08e-3, 5.62e-4 m/s (capillary numbers
// mu |u|max / sigma 1.5e-3, 8.0e-4); at R/40 4.8e-4 m/s (an H200). With the symmetric capillary
// divergence the R/40 run gave 6.8e-3 m/s and failed here (docs/validation.md).
TEST(Validation, DropletSpuriousCurrentsFallWithResolution) {
  SKIP_IF_NO_DEVICE();
  std::vector<const char*> spacings{"2.5e-4", "1.25e-4"};
  if (SPH_FINE) spacings.push_back("6.25e-5");
  double last = 0;
  for (const char* dp : spacings) {
    const auto s = run_case_file("droplet_2d.yaml", {{"particle_spacing", dp}});
    ASSERT_EQ(s.status, sph::RunStatus::kCompleted) << "dp " << dp;
    const double u = err(s, "velocity_max_m_s_t0.12");
    std::printf("[validation]   dp %s: |u|max %.3g m/s, capillary number %.3g\n", dp, u, 1000 * 1e-4 * u / 0.07);
    if (last > 0) EXPECT_LT(u, last) << "dp " << dp << ": the spurious currents did not fall with the spacing";
    last = u;
  }
}

// Rayleigh-Taylor, linear stage: the growth rate of the single mode (k a0 = 0.13) against linear
// theory with viscosity, n = 12.88 1/s. At dp = λ/80 (the CI run too: at λ/40 the initial
// amplitude is under one spacing and the measure is noise, 21%): measured 12.44 1/s, 3.4%.
TEST(Validation, RayleighTaylor2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("rayleigh_taylor_2d.yaml", SPH_FINE ? Overrides{{"particle_spacing", "6.25e-4"}} : Overrides{});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "growth_rate_rel_error"), 0.05);
}

// The seed's periodic duct (docs/ducts.md) against the Kelvin-Helmholtz threshold of its two 5 mm
// layers (long waves, inviscid: ΔU² > g Δρ (ρ1 h2 + ρ2 h1)/(ρ1 ρ2), ΔU > 0.13 m/s; docs/ducts.md).
// Case 1 (ΔU = 0.075 m/s, below) must keep a flat interface and no drops; case 3 (ΔU = 0.915 m/s,
// far above) must deform it and shed drops. 5 cm of duct, dp 5e-4 (10 particles per layer),
// 0.2 s. Measured: case 1 interface std 1e-18 m, no drops (stratified_smooth); case 3 std
// 6.2e-4 m (1.2 dp), 17 drops (stratified_wavy).
TEST(Validation, DuctInterfaceAgainstTheKelvinHelmholtzThreshold) {
  SKIP_IF_NO_DEVICE();
  const Overrides duct{{"particle_spacing", "5e-4"},          {"domain.box.max.x", "0.05"},
                       {"fluid_blocks[0].box.max.x", "0.05"}, {"fluid_blocks[1].box.max.x", "0.05"},
                       {"containers[0].inner.max.x", "0.05"}, {"time.end_time", "0.2"},
                       {"time.output_interval", "0.05"}};
  auto with = [&](const char* water, const char* oil) {
    Overrides o = duct;
    o.push_back({"fluid_blocks[0].velocity.x", water});
    o.push_back({"fluid_blocks[1].velocity.x", oil});
    return run_case_file("duct_periodic_2d.yaml", o);
  };
  const auto stable = with("0.16", "0.085"), unstable = with("1.0", "0.085");
  ASSERT_EQ(stable.status, sph::RunStatus::kCompleted);
  ASSERT_EQ(unstable.status, sph::RunStatus::kCompleted);
  ASSERT_TRUE(stable.regime_measures && unstable.regime_measures);
  const double dp = 5e-4;
  EXPECT_LT(stable.regime_measures->interface_std, 0.1 * dp);
  EXPECT_EQ(stable.regime_measures->drop_diameters[0].size() + stable.regime_measures->drop_diameters[1].size(), 0u);
  EXPECT_EQ(stable.regime, "stratified_smooth");
  EXPECT_GT(unstable.regime_measures->interface_std, dp);
  EXPECT_GE(unstable.regime_measures->drop_diameters[0].size() + unstable.regime_measures->drop_diameters[1].size(), 5u);
  EXPECT_NE(unstable.regime, "stratified_smooth") << unstable.regime_reason;
}

// A channel fed through an inlet with the laminar profile of mean U = 0.1 m/s (Re = 10) and
// drained through an outlet (open_boundaries): the duct must carry the developed profile
// u = 6 U s (H - s)/H² to the outlet and pass the flux U H whole. dp 5e-4 m (20 layers), 0.6 s
// (1.5 flow-through times), Fourtakas δ. Measured (CPU): u_rel_l2 0.0082 at 0.3 s and 0.0089 at
// 0.6 s; flux over U H 1.0038 and 1.0000; max |v| / U 0.031 and 0.047.
TEST(Validation, ChannelInletCarriesTheLaminarProfile) {
  SKIP_IF_NO_DEVICE();
  const sph::RunSummary s = run_case_file("channel_inlet_2d.yaml", {});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  EXPECT_LT(err(s, "u_rel_l2_t0.3"), 0.012);
  EXPECT_LT(err(s, "u_rel_l2_t0.6"), 0.013);
  EXPECT_NEAR(err(s, "mean_u_over_U_t0.3"), 1.0, 0.008);
  EXPECT_NEAR(err(s, "mean_u_over_U_t0.6"), 1.0, 0.008);
  EXPECT_LT(err(s, "v_max_over_U"), 0.07);
}

// The seed's duct fed through inlets (cases/duct_inlet_2d.yaml, case 1: water 0.16, oil 0.085
// m/s), shortened to 50 mm at dp 5e-4 m, 0.3 s: each phase enters through its half of the
// section and the flow must stay smooth stratified, the mass between the planes constant. The
// holdup is no exact answer: it leaves the inlet's area fraction 0.5 as the layers slip and the
// water layer slows at the wall (GPU: 0.524 at 0.3 s); it must stay near it.
TEST(Validation, StratifiedInletKeepsTheHoldup) {
  SKIP_IF_NO_DEVICE();
  const sph::RunSummary s = run_case_file(
      "duct_inlet_2d.yaml", {{"particle_spacing", "5e-4"}, {"fluid_blocks[0].box.max.x", "0.05"},
                             {"fluid_blocks[1].box.max.x", "0.05"}, {"containers[0].inner.max.x", "0.055"},
                             {"domain.box.max.x", "0.056"}, {"open_boundaries.outlet_x", "0.05"},
                             {"time.end_time", "0.3"}});
  ASSERT_EQ(s.status, sph::RunStatus::kCompleted);
  ASSERT_TRUE(s.regime_measures);
  EXPECT_EQ(s.regime, "stratified_smooth") << s.regime_reason;
  EXPECT_NEAR(s.regime_measures->holdup_heavy, 0.5, 0.05);
  EXPECT_LT(s.regime_measures->interface_std, 0.5 * 5e-4);
  EXPECT_NEAR(s.final_mass, s.initial_mass, 0.01 * s.initial_mass);
}

}  // namespace
