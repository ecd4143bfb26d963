// A checked CaseSpec in the engine's terms (SimulationConfig): units as the case gives them,
// every default of case.proto's declarations filled in (sph/model/case_defaults.hpp). The rules a
// case must pass first are validate.cpp's.
#include <cmath>
#include <utility>

#include "sph/caselib/case_file.hpp"
#include "written_or_default.hpp"

namespace sph::caselib {
namespace {

Vec3d to_vec(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }
Box to_box(const v1::Box& b) { return {to_vec(b.min()), to_vec(b.max())}; }
Cut to_cut(const v1::Cut& c) {
  Vec3d n = to_vec(c.normal());
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (auto& x : n) x /= len;
  return {to_vec(c.point()), n};
}

}  // namespace

SimulationConfig to_config(const v1::CaseSpec& c) {
  auto errors = validate(c);
  if (!errors.empty()) throw CaseError(std::move(errors));
  SimulationConfig s;
  s.name = or_default(c.has_name(), c.name(), case_defaults::case_spec_name);
  s.dims = c.dimensions();
  s.dp = c.particle_spacing();
  s.kernel = c.smoothing().kernel() == v1::KERNEL_CUBIC_SPLINE ? KernelType::kCubicSpline : KernelType::kWendlandC2;
  s.coefh = coef_h(c);
  const bool two = c.phases_size() == 2;
  const auto& f = two ? c.phases(0) : c.fluid();
  s.rho0 = f.density();
  s.c0 = f.sound_speed();
  s.c0_factor = or_default(f.has_sound_speed_factor(), f.sound_speed_factor(), case_defaults::fluid_sound_speed_factor);
  s.gamma = or_default(f.has_gamma(), f.gamma(), case_defaults::fluid_gamma);
  if (f.viscosity().has_laminar()) {
    s.viscosity = ViscosityType::kLaminar;
    s.nu = f.viscosity().laminar().kinematic_viscosity();
  } else if (f.viscosity().has_laminar_sps()) {
    const auto& v = f.viscosity().laminar_sps();
    s.viscosity = ViscosityType::kLaminarSps;
    s.nu = v.kinematic_viscosity();
    s.sps_smagorinsky = or_default(v.has_smagorinsky(), v.smagorinsky(), case_defaults::laminar_sps_viscosity_smagorinsky);
    s.sps_blin = or_default(v.has_blin(), v.blin(), case_defaults::laminar_sps_viscosity_blin);
  } else {
    s.viscosity = ViscosityType::kArtificial;
    s.alpha = f.viscosity().artificial().alpha();
  }
  if (two) {
    for (const auto& ph : c.phases()) {
      PhaseConfig pc;
      pc.name = ph.name();
      pc.rho0 = ph.density();
      pc.c0 = ph.sound_speed();
      pc.gamma = or_default(ph.has_gamma(), ph.gamma(), case_defaults::fluid_gamma);
      pc.alpha = ph.viscosity().has_artificial() ? ph.viscosity().artificial().alpha() : 0;
      pc.nu = ph.viscosity().has_laminar()       ? ph.viscosity().laminar().kinematic_viscosity()
              : ph.viscosity().has_laminar_sps() ? ph.viscosity().laminar_sps().kinematic_viscosity()
                                                 : 0;
      s.phases.push_back(pc);
    }
    s.multiphase.background_pressure = c.multiphase().background_pressure();
    s.multiphase.cohesion_length = c.multiphase().cohesion_length();
    s.multiphase.surface_tension = c.multiphase().surface_tension();
    s.multiphase.boundary_phase = c.multiphase().boundary_phase();
  }
  switch (c.shifting().mode()) {
    case v1::SHIFTING_MODE_IGNORE_BOUNDARIES: s.shifting.mode = ShiftingMode::kIgnoreBoundaries; break;
    case v1::SHIFTING_MODE_FULL: s.shifting.mode = ShiftingMode::kFull; break;
    default: s.shifting.mode = ShiftingMode::kNone;
  }
  s.shifting.coefficient = or_default(c.shifting().has_coefficient(), c.shifting().coefficient(), case_defaults::shifting_coefficient);
  s.shifting.free_surface_threshold = c.shifting().free_surface_threshold();
  switch (c.density_diffusion().kind()) {
    case v1::DENSITY_DIFFUSION_KIND_MOLTENI: s.diffusion = DensityDiffusionType::kMolteni; break;
    case v1::DENSITY_DIFFUSION_KIND_FOURTAKAS: s.diffusion = DensityDiffusionType::kFourtakas; break;
    default: s.diffusion = DensityDiffusionType::kNone;
  }
  s.delta = or_default(c.density_diffusion().has_delta(), c.density_diffusion().delta(), case_defaults::density_diffusion_delta);
  s.gravity = to_vec(c.gravity());
  if (c.inclination_deg() != 0) s.gravity = Rotation{-c.inclination_deg(), {0, 0, 0}}.apply_vector(s.gravity);
  const bool has_gravity = s.gravity[0] != 0 || s.gravity[1] != 0 || s.gravity[2] != 0;
  for (const auto& b : c.fluid_blocks()) {
    FluidBlock fb;
    fb.box = to_box(b.box());
    fb.velocity = to_vec(b.velocity());
    fb.hydrostatic = b.has_hydrostatic() ? b.hydrostatic() : has_gravity;
    fb.phase = b.phase();
    if (b.has_rotation()) {
      fb.rotation = {b.rotation().angle_deg(), to_vec(b.rotation().pivot())};
      fb.velocity = fb.rotation.apply_vector(fb.velocity);
      fb.hydrostatic = false;
    }
    for (const auto& cut : b.cuts()) fb.cuts.push_back(to_cut(cut));
    if (!fb.cuts.empty()) fb.hydrostatic = false;
    if (b.has_wave()) {
      fb.wave = {b.wave().level(), b.wave().amplitude(), b.wave().wavelength()};
      fb.above_wave = b.above_wave();
    }
    if (b.has_sphere()) {
      fb.sphere.center = to_vec(b.sphere().center());
      fb.sphere.radius = b.sphere().radius();
      if (b.sphere().has_stretch()) fb.sphere.stretch = to_vec(b.sphere().stretch());
      fb.outside_sphere = b.outside_sphere();
    }
    s.fluid.push_back(fb);
  }
  for (const auto& w : c.walls()) {
    WallBlock wb;
    wb.box = to_box(w.box());
    wb.moving = w.has_motion();
    wb.motion.velocity = to_vec(w.motion().velocity());
    wb.motion.start_time = w.motion().start_time();
    wb.motion.stop_time = w.motion().has_stop_time() ? w.motion().stop_time() : 1e300;
    if (w.has_rotation()) {
      wb.rotation = {w.rotation().angle_deg(), to_vec(w.rotation().pivot())};
      wb.motion.velocity = wb.rotation.apply_vector(wb.motion.velocity);
    }
    for (const auto& cut : w.cuts()) wb.cuts.push_back(to_cut(cut));
    s.walls.push_back(wb);
  }
  for (const auto& t : c.containers()) {
    Container ct;
    ct.inner = to_box(t.inner());
    for (int side : t.walls())
      if (side >= v1::SIDE_X_MIN && side <= v1::SIDE_Z_MAX) ct.sides[side - 1] = true;
    ct.layers = t.layers();
    s.containers.push_back(ct);
  }
  if (c.domain().has_box()) s.domain = to_box(c.domain().box());
  s.periodic = {c.domain().periodic_x(), c.domain().periodic_y(), c.domain().periodic_z()};
  const auto& t = c.time();
  s.integrator = t.integrator() == v1::INTEGRATOR_SYMPLECTIC ? IntegratorType::kSymplectic : IntegratorType::kVerlet;
  s.verlet_corrector_steps = or_default(t.has_verlet_corrector_steps(), t.verlet_corrector_steps(), case_defaults::time_verlet_corrector_steps);
  s.cfl = or_default(t.has_cfl(), t.cfl(), case_defaults::time_cfl);
  s.dt_fixed = t.fixed_dt();
  s.dt_min = t.min_dt();
  s.end_time = t.end_time();
  s.output_interval = t.output_interval();
  s.max_steps = t.max_steps();
  s.max_density_error = or_default(c.stability().has_max_density_error(), c.stability().max_density_error(), case_defaults::stability_max_density_error);
  const auto& r = c.reference();
  switch (r.kind_case()) {
    case v1::Reference::kHydrostatic:
      s.reference.kind = ReferenceKind::kHydrostatic;
      s.reference.sample_times.assign(r.hydrostatic().sample_times().begin(), r.hydrostatic().sample_times().end());
      if (s.reference.sample_times.empty()) s.reference.sample_times.push_back(s.end_time);
      break;
    case v1::Reference::kPoiseuille:
      s.reference.kind = ReferenceKind::kPoiseuille;
      s.reference.sample_times.assign(r.poiseuille().sample_times().begin(), r.poiseuille().sample_times().end());
      break;
    case v1::Reference::kCouette:
      s.reference.kind = ReferenceKind::kCouette;
      s.reference.sample_times.assign(r.couette().sample_times().begin(), r.couette().sample_times().end());
      break;
    case v1::Reference::kDamBreakFront:
      s.reference.kind = ReferenceKind::kDamBreakFront;
      // Data after end_time are not compared (a shortened run keeps its case's data).
      for (const auto& p : r.dam_break_front().data()) {
        if (p.t() > s.end_time) continue;
        s.reference.front_data.push_back({p.t(), p.x()});
        s.reference.sample_times.push_back(p.t());
      }
      // A run shortened before the first point (a benchmark's first 0.02 s) compares nothing.
      if (s.reference.front_data.empty()) s.reference.kind = ReferenceKind::kNone;
      break;
    case v1::Reference::kRayleighTaylor:
      s.reference.kind = ReferenceKind::kRayleighTaylor;
      s.reference.sample_times.assign(r.rayleigh_taylor().sample_times().begin(), r.rayleigh_taylor().sample_times().end());
      s.reference.sample_times.insert(s.reference.sample_times.begin(), 0.0);  // a0, measured
      break;
    case v1::Reference::kDevelopedChannel:
      s.reference.kind = ReferenceKind::kDevelopedChannel;
      s.reference.sample_times.assign(r.developed_channel().sample_times().begin(),
                                      r.developed_channel().sample_times().end());
      if (s.reference.sample_times.empty()) s.reference.sample_times.push_back(s.end_time);
      s.reference.x_min = r.developed_channel().x_min();
      s.reference.x_max = r.developed_channel().x_max();
      break;
    case v1::Reference::kDroplet:
      s.reference.kind = ReferenceKind::kDroplet;
      s.reference.sample_times.assign(r.droplet().sample_times().begin(), r.droplet().sample_times().end());
      if (s.reference.sample_times.empty()) s.reference.sample_times.push_back(s.end_time);
      break;
    default: break;
  }
  if (c.has_open_boundaries()) {
    const auto& ob = c.open_boundaries();
    s.open_boundary.enabled = true;
    s.open_boundary.inlet_x = ob.inlet_x();
    s.open_boundary.outlet_x = ob.outlet_x();
    s.open_boundary.layers = ob.layers();
    s.open_boundary.spares = or_default(ob.has_spares(), ob.spares(), case_defaults::open_boundaries_spares);
    const int vertical = s.dims - 1;  // y in 2D, z in 3D
    for (const auto& b : ob.inlet()) {
      InletBand band;
      band.section.min = {-1e300, -1e300, -1e300};
      band.section.max = {1e300, 1e300, 1e300};
      band.section.min[vertical] = b.min();
      band.section.max[vertical] = b.max();
      if (s.dims == 3 && (b.y_min() != 0 || b.y_max() != 0)) {
        band.section.min[1] = b.y_min();
        band.section.max[1] = b.y_max();
      }
      band.phase = b.phase();
      band.velocity = b.velocity();
      band.profile = b.profile() == v1::INLET_PROFILE_LAMINAR      ? InletProfile::kLaminar
                     : b.profile() == v1::INLET_PROFILE_WALL_LAYER ? InletProfile::kWallLayer
                                                                   : InletProfile::kUniform;
      band.fluctuation = b.fluctuation();
      band.fluctuation_period = b.fluctuation_period();
      s.open_boundary.inlet.push_back(band);
    }
  }
  if (c.has_flow_regime()) {
    s.flow_regime.enabled = true;
    s.flow_regime.bottom = c.flow_regime().duct_bottom();
    s.flow_regime.top = c.flow_regime().duct_top();
    s.flow_regime.x_min = c.flow_regime().x_min();
    s.flow_regime.x_max = c.flow_regime().x_max();
  }
  return s;
}

}  // namespace sph::caselib
