#include "sph/caselib/admission.hpp"

#include "expressions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <utility>

#include "sph/driver/run.hpp"
#include "sph/scene/scene_builder.hpp"
#include "sph/scene/scene_scale.hpp"
#include "sph/caselib/case_file.hpp"

namespace sph::caselib {
namespace {

std::string approx(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

using Errors = std::vector<FieldError>;

// |v| without overflow for any finite components (1e300 squared is inf).
double speed(const Vec3d& v) { return std::hypot(v[0], v[1], v[2]); }

// The engine's std::invalid_argument says "path: why" when one field is at fault.
FieldError field_error(const std::string& what) {
  const auto colon = what.find(": ");
  if (colon != std::string::npos && what.find(' ') > colon) return {what.substr(0, colon), "", what.substr(colon + 2)};
  return {"", "", what};
}

// When a moving wall moves within the run: from its start to its stop or the run's end (empty
// when it starts after the end).
std::pair<double, double> motion_window(const WallBlock& w, double end_time) {
  return {std::max(0.0, w.motion.start_time), std::min(end_time, w.motion.stop_time)};
}

// Weak compressibility holds the density within about 1 % only while c0 ≥ 10 |u|max (Monaghan
// 1994, J. Comput. Phys. 110, §2): a flow fed faster than c0 / 10 by an inlet band or a piston
// is refused here, not found out hours into the run as a density-error stop.
void check_sound_speed_against_feeds(const SimulationConfig& cfg, const std::vector<double>& c0, Errors& errors) {
  const auto phase_field = [&](std::size_t p) {
    return cfg.phases.size() > 1 ? "phases[" + std::to_string(p) + "].sound_speed" : std::string("fluid.sound_speed");
  };
  if (cfg.open_boundary.enabled)
    for (std::size_t k = 0; k < cfg.open_boundary.inlet.size(); ++k) {
      const InletBand& b = cfg.open_boundary.inlet[k];
      const std::size_t p = std::min(std::size_t(std::max(b.phase, 0)), c0.size() - 1);
      if (c0[p] < 10 * b.velocity)
        errors.push_back({"open_boundaries.inlet[" + std::to_string(k) + "].velocity", approx(b.velocity),
                          "is over a tenth of its phase's sound speed c0 = " + approx(c0[p]) +
                              " m/s: weak compressibility needs c0 >= 10 x the fastest inlet, so give " +
                              phase_field(p) + " at least " + approx(10 * b.velocity) + " m/s"});
    }
  // A piston pushes whichever phase is before it: held to the slowest sound speed.
  const double c_min = *std::min_element(c0.begin(), c0.end());
  for (std::size_t k = 0; k < cfg.walls.size(); ++k) {
    const WallBlock& w = cfg.walls[k];
    if (!w.moving) continue;
    const double u = speed(w.motion.velocity);
    if (c_min < 10 * u)
      errors.push_back({"walls[" + std::to_string(k) + "].motion.velocity", approx(u),
                        "is over a tenth of the sound speed c0 = " + approx(c_min) +
                            " m/s: weak compressibility needs c0 >= 10 x the fastest piston, so raise the sound speed "
                            "to at least " + approx(10 * u) + " m/s"});
  }
}

// When a piston moving at v from t0 first reaches a fixed wall, by the swept boxes (each wall
// shrunk by dp/2 so that walls drawn touching, a piston sliding along its reservoir's floor,
// do not count): the largest entry time over the axes, if it comes before every exit.
// Negative: never.
double time_to_reach(const Box& moving, const Vec3d& v, const Box& fixed, int dims, double tol) {
  double enter = 0, leave = 1e300;
  for (int a = 0; a < dims; ++a) {
    const double lo = fixed.min[a] + tol, hi = fixed.max[a] - tol;
    if (v[a] == 0) {
      if (moving.max[a] <= lo || moving.min[a] >= hi) return -1;
      continue;
    }
    const double t1 = (lo - moving.max[a]) / v[a], t2 = (hi - moving.min[a]) / v[a];
    enter = std::max(enter, std::min(t1, t2));
    leave = std::min(leave, std::max(t1, t2));
  }
  return enter < leave && leave > 0 ? enter : -1;
}

// A piston that would run into a wall before the run's end (its reservoir shorter than its
// travel) crushes the last fluid against that wall: the density error stops the run there,
// hours in. Unrotated walls only (a turned box's bounds are not its shape).
void check_pistons_stay_clear(const SimulationConfig& cfg, Errors& errors) {
  for (std::size_t k = 0; k < cfg.walls.size(); ++k) {
    const WallBlock& w = cfg.walls[k];
    if (!w.moving || w.rotation.active()) continue;
    const auto [t0, t1] = motion_window(w, cfg.end_time);
    if (t1 <= t0) continue;
    for (std::size_t j = 0; j < cfg.walls.size(); ++j) {
      const WallBlock& f = cfg.walls[j];
      if (j == k || f.moving || f.rotation.active()) continue;
      const double t = time_to_reach(w.box, w.motion.velocity, f.box, cfg.dims, cfg.dp / 2);
      if (t <= 0 || t0 + t >= t1) continue;  // already touching as drawn, never, or after the end
      errors.push_back({"walls[" + std::to_string(k) + "].motion.velocity", approx(speed(w.motion.velocity)),
                        "this piston would reach walls[" + std::to_string(j) + "] at t = " + approx(t0 + t) +
                            " s, before the run's end (" + approx(t1) +
                            " s): lengthen what it pushes (its reservoir), slow it, or stop it sooner "
                            "(motion.stop_time)"});
      break;
    }
  }
}

// An outlet with nothing feeding the duct (no inlet band, no piston) drains it: the run would
// spend its steps on a duct that empties.
void check_outlet_is_fed(const SimulationConfig& cfg, Errors& errors) {
  if (!cfg.open_boundary.enabled || !cfg.open_boundary.inlet.empty()) return;
  for (const WallBlock& w : cfg.walls) {
    const auto [t0, t1] = motion_window(w, cfg.end_time);
    if (w.moving && speed(w.motion.velocity) > 0 && t0 < t1) return;
  }
  errors.push_back({"open_boundaries.inlet", "[]",
                    "the outlet has nothing to feed it (no inlet band and no moving wall): the fluid would drain "
                    "out of the duct; give the inlet its bands, or a piston that pushes the fluid in"});
}

// The sound speed of each phase; a derived one (from gravity and the fluid's height) that is not
// a usable number names the gravity that gave it.
std::vector<double> checked_sound_speeds(const SimulationConfig& cfg, Errors& errors) {
  std::vector<double> c0;
  try {
    c0 = scene_sound_speeds(cfg);
  } catch (const std::invalid_argument& e) {
    errors.push_back(field_error(e.what()));
    return {};
  }
  for (double c : c0)
    if (!(std::isfinite(c) && c > 0)) {
      errors.push_back({"gravity", approx(speed(cfg.gravity)) + " m/s²",
                        "gives the sound speed sound_speed_factor · sqrt(|g| H) = " + approx(c) +
                            " m/s, not a usable speed: give sound_speed, or a gravity that is"});
      return {};
    }
  return c0;
}

// What makes c0, in a refusal that follows from it.
std::string sound_speed_origin(const SimulationConfig& cfg) {
  bool derived = cfg.two_phase() ? false : cfg.c0 <= 0;
  for (const auto& p : cfg.phases) derived = derived || p.c0 <= 0;
  return derived ? " (from gravity, |g| = " + approx(speed(cfg.gravity)) + " m/s²: give sound_speed to set it)" : "";
}

// The engine holds particle state in 32-bit floats (largest about 3.4e38, smallest normal
// 1.2e-38): a density, a velocity or a pressure scale beyond these bounds, with room for the
// sums of a neighbourhood, would become an infinity, a 0 or a NaN in the first step.
constexpr double kFloatLarge = 1e30, kFloatSmall = 1e-30;

void check_single_precision(const SimulationConfig& cfg, const std::vector<double>& c0, Errors& errors) {
  const auto too_large = [&](const std::string& path, double v, const std::string& what) {
    if (std::abs(v) > kFloatLarge)
      errors.push_back({path, approx(v), what + " beyond what the engine's single-precision state holds (at most " +
                                             approx(kFloatLarge) + ")"});
  };
  const double volume = std::pow(cfg.dp, cfg.dims);
  const std::size_t n = cfg.two_phase() ? cfg.phases.size() : 1;
  for (std::size_t k = 0; k < n && k < c0.size(); ++k) {
    const std::string base = cfg.two_phase() ? "phases[" + std::to_string(k) + "]" : "fluid";
    const double rho0 = cfg.two_phase() ? cfg.phases[k].rho0 : cfg.rho0;
    const double gamma = cfg.two_phase() ? cfg.phases[k].gamma : cfg.gamma;
    const double pressure = rho0 * c0[k] * c0[k] / gamma;  // Tait's B
    too_large(base + ".density", rho0, "is");
    // The sound speed given, or derived from gravity (the error then says so).
    const std::string origin = (cfg.two_phase() ? cfg.phases[k].c0 : cfg.c0) > 0 ? "" : sound_speed_origin(cfg);
    if (std::abs(rho0) <= kFloatLarge && !(pressure >= kFloatSmall && pressure <= kFloatLarge))
      errors.push_back({base + ".sound_speed", approx(c0[k]),
                        "gives, with ρ0 = " + approx(rho0) + " kg/m³, the pressure scale ρ0 c0² / γ = " + approx(pressure) +
                            " Pa, outside what the engine's single-precision state holds (" + approx(kFloatSmall) +
                            " to " + approx(kFloatLarge) + ")" + origin});
    if (rho0 * volume < kFloatSmall)
      errors.push_back({base + ".density", approx(rho0),
                        "gives a particle mass ρ0 dp^D = " + approx(rho0 * volume) +
                            " kg, below what the engine's single-precision state holds (at least " + approx(kFloatSmall) +
                            ")"});
  }
  for (int d = 0; d < 3; ++d) too_large(std::string("gravity.") + "xyz"[d], cfg.gravity[d], "is");
  for (std::size_t i = 0; i < cfg.fluid.size(); ++i)
    too_large("fluid_blocks[" + std::to_string(i) + "].velocity", speed(cfg.fluid[i].velocity), "is a speed");
  for (std::size_t i = 0; i < cfg.walls.size(); ++i)
    too_large("walls[" + std::to_string(i) + "].motion.velocity", speed(cfg.walls[i].motion.velocity), "is a speed");
  too_large("multiphase.surface_tension", cfg.multiphase.surface_tension, "is");
  too_large("multiphase.background_pressure", cfg.multiphase.background_pressure, "is");
}

AdmittedCase admit(const v1::CaseSpec& spec, const AdmissionLimits& limits) {
  AdmittedCase a;
  a.spec = spec;
  resolve_expressions(a.spec);  // a case sent as a message may carry its expressions unworked
  a.config = to_config(a.spec);  // the field rules: every bad field at once
  const SimulationConfig& cfg = a.config;
  const double h = smoothing_length(cfg.dims, cfg.dp, cfg.coefh);
  // Bounds from the boxes alone, before any particle is allocated.
  const SceneScale scale = estimate_scale(cfg, h);
  if (!(scale.particles <= double(limits.max_particles)))
    throw CaseTooLarge("the scene would hold up to " + approx(scale.particles) +
                       " particles (fluid blocks, walls and tanks at particle_spacing " + approx(cfg.dp) +
                       " m); this daemon accepts at most " + std::to_string(limits.max_particles) +
                       " (its max_particles setting)");
  if (!(scale.cells <= limits.max_cells))
    throw CaseTooLarge("the domain needs about " + approx(scale.cells) + " neighbour cells of side 2h = " +
                       approx(2 * h) + " m; this daemon accepts at most " + approx(limits.max_cells) +
                       " (shrink the domain or the boxes)");
  Errors errors;
  const std::vector<double> c0 = checked_sound_speeds(cfg, errors);
  if (!c0.empty()) {
    const double c_max = *std::max_element(c0.begin(), c0.end());
    check_single_precision(cfg, c0, errors);
    check_sound_speed_against_feeds(cfg, c0, errors);
    const double largest_dt = cfg.dt_fixed > 0 ? cfg.dt_fixed : cfg.cfl * h / c_max;
    const double steps = cfg.end_time / largest_dt;
    if (!(steps <= limits.max_steps))
      errors.push_back({cfg.dt_fixed > 0 ? "time.fixed_dt" : "time.end_time",
                        approx(cfg.dt_fixed > 0 ? cfg.dt_fixed : cfg.end_time),
                        "the run would take at least " + approx(steps) + " steps (end_time / " +
                            (cfg.dt_fixed > 0 ? std::string("fixed_dt")
                                              : "the acoustic step C_CFL h / c0 = " + approx(largest_dt) + " s, c0 = " +
                                                    approx(c_max) + " m/s" + sound_speed_origin(cfg)) +
                            "); at most " + approx(limits.max_steps) + " are accepted"});
    // A floor above the largest step stops the run at its first step (dt_floor).
    if (cfg.dt_min > 0 && !(cfg.dt_min < largest_dt))
      errors.push_back({"time.min_dt", approx(cfg.dt_min),
                        "is not below the largest step the case can take (" +
                            std::string(cfg.dt_fixed > 0 ? "fixed_dt" : "C_CFL h / c0") + " = " + approx(largest_dt) +
                            " s): the run would stop at its first step"});
  }
  check_pistons_stay_clear(cfg, errors);
  check_outlet_is_fed(cfg, errors);
  if (!errors.empty()) throw CaseError(std::move(errors));
  try {
    const InitialParticles scene = build_scene(cfg, h, c0);
    a.particles = scene.size();
    (void)resolve_params(cfg, scene);
  } catch (const std::invalid_argument& e) {
    // The scene itself does not fit (a periodic axis too short, walls outside the domain...).
    throw CaseError({field_error(e.what())});
  } catch (const std::length_error&) {
    throw CaseTooLarge("the scene would hold more particles than this machine can index (" + approx(scale.particles) +
                       " estimated)");
  } catch (const std::bad_alloc&) {
    throw CaseTooLarge("building the scene ran out of memory (" + approx(scale.particles) + " particles estimated)");
  }
  if (double(a.particles) > double(limits.max_particles))
    throw CaseTooLarge("the scene has " + std::to_string(a.particles) + " particles; this daemon accepts at most " +
                       std::to_string(limits.max_particles));
  return a;
}

}  // namespace

AdmittedCase admit_case(const v1::CaseSpec& spec, const AdmissionLimits& limits) {
  try {
    return admit(spec, limits);
  } catch (const CaseError&) {
    throw;
  } catch (const CaseTooLarge&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw CaseTooLarge("admitting the case ran out of memory");
  } catch (const std::exception& e) {
    // Whatever else a case's values provoke is the case's fault, said as such, never UNKNOWN.
    throw CaseError({field_error(e.what())});
  }
}

AdmissionLimits unlimited() {
  AdmissionLimits l;
  l.max_particles = std::numeric_limits<long>::max();
  l.max_cells = std::numeric_limits<double>::infinity();
  l.max_steps = std::numeric_limits<double>::infinity();
  return l;
}

}  // namespace sph::caselib
