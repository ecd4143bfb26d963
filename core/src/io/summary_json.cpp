#include "sph/io/summary_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sph/engine/run.hpp"

namespace sph {

std::string summary_json(const RunSummary& s) {
  using nlohmann::json;
  auto num = [](double v) -> json { return std::isfinite(v) ? json(v) : json(nullptr); };
  json j;
  j["name"] = s.name;
  j["status"] = s.status;
  j["device"] = s.device;
  j["dims"] = s.dims;
  j["particles"] = s.particles;
  j["fluid_particles"] = s.fluid_particles;
  j["boundary_particles"] = s.boundary_particles;
  j["steps"] = s.steps;
  j["t_end"] = num(s.t_end);
  j["wall_s"] = num(s.wall_s);
  j["particle_steps_per_s"] = num(s.particle_steps_per_s);
  j["max_density_error"] = num(s.max_density_error);
  j["governing_dt_limit"] = s.governing_dt_limit;
  j["dt_limit_counts"] = s.dt_limit_counts;
  j["h"] = s.h;
  j["c0"] = s.c0;
  j["dp"] = s.dp;
  j["particle_mass"] = s.mass;
  j["mass_initial"] = s.initial_mass;
  j["mass_final"] = s.final_mass;
  j["kinetic_energy"] = num(s.kinetic_energy);
  j["momentum"] = {num(s.momentum[0]), num(s.momentum[1]), num(s.momentum[2])};
  json e = json::object();
  for (const auto& [k, v] : s.errors) e[k] = num(v);
  j["errors"] = e;
  j["frames"] = s.frames;
  j["frames_h5"] = s.frames_h5;
  j["frames_xdmf"] = s.frames_xdmf;
  if (s.resumed_from) j["resumed_from_t"] = *s.resumed_from;
  if (!s.checkpoint.empty()) j["checkpoint"] = s.checkpoint;
  if (s.failure) {
    j["failure"] = {{"limit", s.failure->limit},
                    {"message", s.failure->message},
                    {"particle", s.failure->particle},
                    {"value", num(s.failure->value)},
                    {"threshold", num(s.failure->threshold)},
                    {"time", s.failure_time ? num(*s.failure_time) : json(nullptr)},
                    {"step", s.failure_step ? json(*s.failure_step) : json(nullptr)}};
  }
  return j.dump(2);
}

}  // namespace sph
