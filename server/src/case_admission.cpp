#include "sph/server/case_admission.hpp"

#include <cmath>

#include "sph/engine/run.hpp"
#include "sph/scene/scene_builder.hpp"
#include "sph/spec/case_file.hpp"

namespace sph::server {

AdmittedCase admit_case(const v1::CaseSpec& spec, long max_particles) {
  AdmittedCase a;
  a.config = spec::to_config(spec);
  const SimulationConfig& cfg = a.config;
  // A bound from the fluid blocks alone, before any particle is allocated: a case of a billion
  // particles is refused without the daemon trying to build it.
  double fluid = 0;
  for (const auto& b : cfg.fluid) {
    double cells = 1;
    for (int d = 0; d < cfg.dims; ++d) cells *= std::max(0.0, b.box.max[d] - b.box.min[d]) / cfg.dp;
    fluid += cells;
  }
  if (fluid > double(max_particles))
    throw CaseTooLarge("the fluid blocks alone hold about " + std::to_string(long(fluid)) +
                       " particles; this daemon accepts at most " + std::to_string(max_particles) +
                       " (its max_particles setting, from the machine's memory)");
  try {
    const double h = smoothing_length(cfg.dims, cfg.dp, cfg.coefh);
    const InitialParticles scene = build_scene(cfg, h, scene_sound_speeds(cfg));
    a.particles = scene.size();
    (void)resolve_params(cfg, scene);
  } catch (const std::invalid_argument& e) {
    // The scene itself does not fit (a periodic axis too short, walls outside the domain...).
    throw spec::CaseError({{"", "", e.what()}});
  }
  if (long(a.particles) > max_particles)
    throw CaseTooLarge("the scene has " + std::to_string(a.particles) + " particles; this daemon accepts at most " +
                       std::to_string(max_particles));
  return a;
}

}  // namespace sph::server
