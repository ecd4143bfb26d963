// Stiff and extreme cases (docs/stability.md): each either runs stably and reports its
// conservation figures, or stops early with the limit it broke named. Never NaN: every summary
// figure and every number of the last frame written is finite. Each prints its row of the table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sph/driver/run.hpp"
#include "sph/io/frame_writer.hpp"
#include "sph/caselib/case_file.hpp"

namespace {

using Overrides = std::vector<std::pair<std::string, std::string>>;

struct Extreme {
  const char* name;
  const char* file;
  Overrides sets;
  bool must_complete;  // false: stopping with a named limit is the expected outcome too
};

void all_finite(const std::vector<float>& v, const char* what) {
  for (float x : v) ASSERT_TRUE(std::isfinite(x)) << what;
}

void check(const Extreme& e) {
  auto spec = sph::caselib::load_case_file(std::string(SPH_CASES_DIR) + "/" + e.file);
  for (const auto& [k, v] : e.sets) sph::caselib::set_field(spec, k, v);
  const sph::SimulationConfig cfg = sph::caselib::to_config(spec);
  sph::RunOptions opt;
  opt.device = sph::DeviceChoice::kCpu;
  opt.out_dir = (std::filesystem::temp_directory_path() / (std::string("sph_stability_") + e.name)).string();
  const sph::RunSummary s = sph::run_case(cfg, opt);
  const double mass_change = s.initial_mass > 0 ? std::abs(s.final_mass - s.initial_mass) / s.initial_mass : 0;
  double p = 0;
  for (double m : s.momentum) p += m * m;
  std::printf("[stability] | %s | %s | %ld | %.3g | %.3g | %.2e | %s |\n", e.name,
              s.governing_dt_limit.c_str(), s.steps, s.t_end, s.max_density_error, mass_change,
              s.status == sph::RunStatus::kCompleted
                  ? "completed"
                  : ("stopped: " +
                     (s.failure ? s.failure->limit : std::string(sph::run_status_name(s.status))))
                        .c_str());
  // Never NaN: the summary and the last frame written.
  EXPECT_TRUE(std::isfinite(s.max_density_error));
  EXPECT_TRUE(std::isfinite(s.kinetic_energy));
  EXPECT_TRUE(std::isfinite(p));
  ASSERT_GT(s.frames, 0);
  const sph::Frame f = sph::read_frame(s.frames_h5, s.frames - 1);
  for (double x : f.pos) ASSERT_TRUE(std::isfinite(x)) << "position";
  all_finite(f.vel, "velocity");
  all_finite(f.rho, "density");
  all_finite(f.pressure, "pressure");
  if (s.status == sph::RunStatus::kCompleted) {
    EXPECT_LE(s.max_density_error, cfg.max_density_error);
    EXPECT_LT(mass_change, 1e-12);  // particles carry fixed masses: none is lost
  } else {
    EXPECT_FALSE(e.must_complete) << e.name << " stopped: "
                                  << (s.failure ? s.failure->message
                                                : std::string(sph::run_status_name(s.status)));
    ASSERT_TRUE(s.failure.has_value());
    const std::set<std::string> named{"density_error", "left_domain", "dt_floor", "non_finite"};
    EXPECT_TRUE(named.count(s.failure->limit)) << s.failure->limit;
    EXPECT_FALSE(s.failure->message.empty());
  }
}

TEST(Stability, DensityRatio1To1000) {
  check({"density_ratio_1_1000", "layers_air_water_2d.yaml",
         {{"phases[1].density", "1.0"}, {"particle_spacing", "0.02"}, {"time.end_time", "0.5"},
          {"reference.hydrostatic.sample_times", "[0.5]"}},
         true});
}
TEST(Stability, ViscosityRatio1To100) {
  check({"viscosity_ratio_1_100", "poiseuille_two_phase_2d.yaml",
         {{"phases[1].viscosity.laminar.kinematic_viscosity", "1e-4"}, {"particle_spacing", "1e-4"},
          {"time.end_time", "0.3"}, {"reference.poiseuille.sample_times", "[0.3]"}},
         true});
}
TEST(Stability, TensionDominatedSmallDroplet) {
  // R = 0.75 mm at dp = 2.5e-4: three spacings across the radius; σ/R = 93 Pa.
  check({"small_droplet_r_3dp", "droplet_2d.yaml",
         {{"particle_spacing", "2.5e-4"}, {"fluid_blocks[0].sphere.radius", "0.00075"},
          {"fluid_blocks[1].sphere.radius", "0.00075"}, {"time.end_time", "0.05"},
          {"reference.droplet.sample_times", "[0.05]"}},
         false});
}
TEST(Stability, FastJetLargeSoundSpeed) { check({"fast_jet_10m_s", "jet_2d.yaml", {{"particle_spacing", "0.004"}}, true}); }
TEST(Stability, UnderResolvedDamBreak) {
  // Six particles across the column's width.
  check({"under_resolved_dam_break", "dam_break_2d.yaml", {{"particle_spacing", "0.16"}, {"time.end_time", "0.6"}}, false});
}
TEST(Stability, SoundSpeedTooLow) {
  // c0 = 2 sqrt(g H) = 8.9 m/s for a flow reaching sqrt(2 g H) = 6.3 m/s: Mach 0.7.
  check({"c0_too_low", "dam_break_2d.yaml",
         {{"fluid.sound_speed_factor", "2"}, {"particle_spacing", "0.04"}, {"time.end_time", "0.6"}}, false});
}

}  // namespace
