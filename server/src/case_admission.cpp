#include "sph/server/case_admission.hpp"

#include <algorithm>
#include <cmath>
#include <new>

#include "sph/engine/run.hpp"
#include "sph/scene/scene_builder.hpp"
#include "sph/scene/scene_scale.hpp"
#include "sph/spec/case_file.hpp"

namespace sph::server {
namespace {

std::string approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Weak compressibility holds the density within about 1 % only while c0 ≥ 10 |u|max (Monaghan
// 1994, J. Comput. Phys. 110, §2): a flow fed faster than c0 / 10 by an inlet band or a piston
// is refused here, not found out hours into the run as a density-error stop.
void check_sound_speed_against_feeds(const SimulationConfig& cfg, const std::vector<double>& c0) {
  const auto phase_field = [&](std::size_t p) {
    return cfg.phases.size() > 1 ? "phases[" + std::to_string(p) + "].sound_speed" : std::string("fluid.sound_speed");
  };
  if (cfg.open_boundary.enabled)
    for (std::size_t k = 0; k < cfg.open_boundary.inlet.size(); ++k) {
      const InletBand& b = cfg.open_boundary.inlet[k];
      const std::size_t p = std::min(std::size_t(std::max(b.phase, 0)), c0.size() - 1);
      if (c0[p] < 10 * b.velocity)
        throw spec::CaseError({{"open_boundaries.inlet[" + std::to_string(k) + "].velocity", approx(b.velocity),
                                "is over a tenth of its phase's sound speed c0 = " + approx(c0[p]) +
                                    " m/s: weak compressibility needs c0 >= 10 x the fastest inlet, so give " +
                                    phase_field(p) + " at least " + approx(10 * b.velocity) + " m/s"}});
    }
  // A piston pushes whichever phase is before it: held to the slowest sound speed.
  const double c_min = *std::min_element(c0.begin(), c0.end());
  for (std::size_t k = 0; k < cfg.walls.size(); ++k) {
    const WallBlock& w = cfg.walls[k];
    if (!w.moving) continue;
    const Vec3d& v = w.motion.velocity;
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (c_min < 10 * speed)
      throw spec::CaseError({{"walls[" + std::to_string(k) + "].motion.velocity", approx(speed),
                              "is over a tenth of the sound speed c0 = " + approx(c_min) +
                                  " m/s: weak compressibility needs c0 >= 10 x the fastest piston, so raise the sound speed "
                                  "to at least " + approx(10 * speed) + " m/s"}});
  }
}

}  // namespace

AdmittedCase admit_case(const v1::CaseSpec& spec, const AdmissionLimits& limits) {
  AdmittedCase a;
  a.config = spec::to_config(spec);
  const SimulationConfig& cfg = a.config;
  const double h = smoothing_length(cfg.dims, cfg.dp, cfg.coefh);
  // Bounds from the boxes alone, before any particle is allocated.
  const SceneScale scale = estimate_scale(cfg, h);
  if (scale.particles > double(limits.max_particles))
    throw CaseTooLarge("the scene would hold up to " + approx(scale.particles) +
                       " particles (fluid blocks, walls and tanks at particle_spacing " + approx(cfg.dp) +
                       " m); this daemon accepts at most " + std::to_string(limits.max_particles) +
                       " (its max_particles setting)");
  if (scale.cells > limits.max_cells)
    throw CaseTooLarge("the domain needs about " + approx(scale.cells) + " neighbour cells of side 2h = " +
                       approx(2 * h) + " m; this daemon accepts at most " + approx(limits.max_cells) +
                       " (shrink the domain or the boxes)");
  const std::vector<double> c0 = scene_sound_speeds(cfg);
  const double c_max = *std::max_element(c0.begin(), c0.end());
  check_sound_speed_against_feeds(cfg, c0);
  const double largest_dt = cfg.dt_fixed > 0 ? cfg.dt_fixed : cfg.cfl * h / c_max;
  const double steps = cfg.end_time / largest_dt;
  if (!(steps <= limits.max_steps))
    throw spec::CaseError(
        {{cfg.dt_fixed > 0 ? "time.fixed_dt" : "time.end_time", approx(cfg.dt_fixed > 0 ? cfg.dt_fixed : cfg.end_time),
          "the run would take at least " + approx(steps) + " steps (end_time / " +
              (cfg.dt_fixed > 0 ? std::string("fixed_dt") : "the acoustic step C_CFL h / c0 = " + approx(largest_dt) + " s") +
              "); at most " + approx(limits.max_steps) + " are accepted"}});
  try {
    const InitialParticles scene = build_scene(cfg, h, c0);
    a.particles = scene.size();
    (void)resolve_params(cfg, scene);
  } catch (const std::invalid_argument& e) {
    // The scene itself does not fit (a periodic axis too short, walls outside the domain...).
    throw spec::CaseError({{"", "", e.what()}});
  } catch (const std::bad_alloc&) {
    throw CaseTooLarge("building the scene ran out of memory (" + approx(scale.particles) + " particles estimated)");
  }
  if (long(a.particles) > limits.max_particles)
    throw CaseTooLarge("the scene has " + std::to_string(a.particles) + " particles; this daemon accepts at most " +
                       std::to_string(limits.max_particles));
  return a;
}

}  // namespace sph::server
