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

#include "sph/engine/run.hpp"
#include "sph/spec/case_file.hpp"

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

sph::RunSummary run_case_file(const std::string& file, const Overrides& sets) {
  auto spec = sph::spec::load_case_file(std::string(SPH_CASES_DIR) + "/" + file);
  for (const auto& [k, v] : sets) sph::spec::set_field(spec, k, v);
  const sph::SimulationConfig cfg = sph::spec::to_config(spec);
  sph::RunOptions opt;
  opt.device = test_device();
  opt.out_dir = (std::filesystem::temp_directory_path() / ("sph_validation_" + cfg.name)).string();
  const sph::RunSummary s = sph::run_case(cfg, opt);
  std::printf("[validation] %s on %s: dp %g, %zu particles (%zu fluid), %ld steps, wall %.2f s, status %s\n",
              file.c_str(), s.device.c_str(), cfg.dp, s.particles, s.fluid_particles, s.steps, s.wall_s, s.status.c_str());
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
  ASSERT_EQ(s.status, "completed");
  EXPECT_LT(err(s, "pressure_rel_l2"), SPH_FINE ? 0.02 : 0.03);
  EXPECT_LT(err(s, "pressure_max_abs_over_rho_g_H"), SPH_FINE ? 0.03 : 0.045);
}

// The same in 3D, a 0.3 m cube of water after 1 s. Coarse (dp 0.02, 15 layers): measured
// 0.023 (L2), 0.025 (max/ρgH).
TEST(Validation, Hydrostatic3D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("hydrostatic_3d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "0.02"}});
  ASSERT_EQ(s.status, "completed");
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
  ASSERT_EQ(s.status, "completed");
  EXPECT_LT(err(s, "velocity_rel_l2_max"), 0.035);
  EXPECT_LT(err(s, "velocity_rel_l2_t0.0225"), 0.03);
}

// Start-up Couette with a sliding plate: series solution at t = 0.05, 0.2, 1 s.
// Coarse (dp 1e-4, 10 across): measured 0.0253 (t = 0.05), 0.0013 (t = 1, steady).
TEST(Validation, Couette2D) {
  SKIP_IF_NO_DEVICE();
  const auto s = run_case_file("couette_2d.yaml", SPH_FINE ? Overrides{} : Overrides{{"particle_spacing", "1e-4"}});
  ASSERT_EQ(s.status, "completed");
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
  ASSERT_EQ(s.status, "completed");
  EXPECT_EQ(err(s, "front_points"), 12);
  EXPECT_LT(err(s, "front_mean_abs_error_m"), 0.3);
  EXPECT_LT(err(s, "front_max_abs_error_m"), 0.4);
  EXPECT_NEAR(err(s, "front_x_t0.09203"), 1.128, 0.06);  // the first point, before the spreading
}

}  // namespace
