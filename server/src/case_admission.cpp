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
