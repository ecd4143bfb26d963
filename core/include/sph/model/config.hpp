#pragma once
// The engine's plain C++ configuration of one run. core/ knows nothing of protobuf: caselib/
// translates a user's CaseSpec into this, after validating it field by field. A field a case may
// leave out starts at the default case.proto declares for it (case_defaults.hpp, generated).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "sph/model/case_defaults.hpp"
#include "sph/physics/density_diffusion.hpp"
#include "sph/physics/inlet_fluctuation.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/open_boundary.hpp"
#include "sph/physics/viscosity.hpp"

namespace sph {

using Vec3d = std::array<double, 3>;

struct Box {
  Vec3d min{0, 0, 0};  // m
  Vec3d max{0, 0, 0};  // m
};

// Prescribed motion of a set of boundary particles: constant velocity between two times.
struct Motion {
  Vec3d velocity{0, 0, 0};  // m/s
  double start_time = 0;    // s
  double stop_time = 1e300; // s
};

// A sphere (a circle in 2D); an ellipsoid (ellipse) of semi-axes radius·stretch[d].
struct Sphere {
  Vec3d center{0, 0, 0};   // m
  double radius = 0;       // m; 0: no sphere
  Vec3d stretch{1, 1, 1};  // per axis, > 0

  // Whether p lies inside, on `dims` axes.
  bool contains(const Vec3d& p, int dims) const {
    double q = 0;
    for (int d = 0; d < dims; ++d) {
      const double s = (p[d] - center[d]) / (radius * stretch[d]);
      q += s * s;
    }
    return q < 1;
  }
};

// A wavy level across the vertical axis (y in 2D, z in 3D): level + amplitude·cos(2π x/wavelength).
struct Wave {
  double level = 0;       // m
  double amplitude = 0;   // m
  double wavelength = 0;  // m; 0: no wave
};

// A block of fluid particles on the dp lattice, filling `box` (only inside `sphere`, or only
// outside it with `outside_sphere`, when a sphere is given: two blocks with the same box, one
// inside and one outside, make a drop in a surrounding fluid on one lattice). Likewise `wave`
// keeps the points below it (above it with `above_wave`): a perturbed interface.
// A turn about z through `pivot` (the block's lattice and velocity turn with it).
struct Rotation {
  double angle_deg = 0;
  Vec3d pivot{0, 0, 0};
  bool active() const { return angle_deg != 0; }
  Vec3d apply(const Vec3d& p) const;       // a point
  Vec3d apply_vector(const Vec3d& v) const;  // a direction (velocity)
};

// A plane that trims a block: only its particles on the side `normal` points to (world frame,
// after the rotation) are kept, and only those at least kCutMargin·dp from the plane, so two
// blocks cut by one plane from either side (a mitred pipe bend) meet with no pair closer than
// 2·kCutMargin·dp and no gap wider than (1 + 2·kCutMargin)·dp.
struct Cut {
  Vec3d point{0, 0, 0};
  Vec3d normal{1, 0, 0};  // unit length
};
inline constexpr double kCutMargin = 0.3;
bool kept_by_cuts(const std::vector<Cut>& cuts, const Vec3d& p, double dp);

// Where the flow-regime measures look (analysis/flow_regime.hpp); off unless enabled.
struct FlowRegimeConfig {
  bool enabled = false;
  double bottom = 0, top = 0;  // m, the duct's inner walls (y)
  double x_min = 0, x_max = 0; // m; both 0: the domain's x extent
};

struct FluidBlock {
  Box box;
  Sphere sphere;
  bool outside_sphere = false;
  Wave wave;
  bool above_wave = false;
  Vec3d velocity{0, 0, 0};  // initial velocity, m/s
  bool hydrostatic = true;  // initial density from the hydrostatic pressure of the fluid column above
  int phase = 0;            // index into SimulationConfig::phases (two-phase scenes)
  Rotation rotation;        // velocity above is already turned
  std::vector<Cut> cuts;
};

// A box of boundary particles on the dp lattice (a wall, plate or piston).
struct WallBlock {
  Box box;
  bool moving = false;
  Motion motion;            // its velocity already turned by `rotation`
  Rotation rotation;
  std::vector<Cut> cuts;
};

// A rectangular tank: walls `layers` deep outside the inner box on the listed sides.
struct Container {
  Box inner;
  std::array<bool, 6> sides{};  // -x, +x, -y, +y, -z, +z
  int layers = 0;               // 0: enough for the kernel support, ceil(2h/dp)
};

// One fluid of a two-phase scene (Mokos et al. 2015; docs/physics.md). Viscosity follows the case's
// one law (artificial or laminar); each phase has its own coefficient.
struct PhaseConfig {
  std::string name;        // "water", "oil": labels in logs and summaries
  double rho0 = 1000;      // kg/m³
  double c0 = 0;           // m/s; 0: c0_factor · sqrt(|g| H), as for one fluid
  double gamma = case_defaults::fluid_gamma;
  double alpha = 0.01;     // artificial viscosity α
  double nu = 1e-6;        // laminar kinematic viscosity, m²/s
};

// Terms of the two-phase model. Active when SimulationConfig::phases has two entries.
struct MultiphaseConfig {
  double background_pressure = 0;  // P_f, Pa, added to every particle's pressure
  // Mokos' cohesion of the lighter phase, a = 1.5 |g| (ρ_heavy/ρ_light) L; L here, m. 0: off.
  double cohesion_length = 0;
  double surface_tension = 0;      // σ of the pair, N/m; 0: off
  int boundary_phase = 0;          // the phase whose ρ0, c0, γ and particle mass walls take
};

// Particle shifting (Lind et al. 2012; DualSPHysics' modes).
enum class ShiftingMode { kNone, kIgnoreBoundaries, kFull };

struct ShiftingConfig {
  ShiftingMode mode = ShiftingMode::kNone;
  double coefficient = case_defaults::shifting_coefficient;  // A in D = A h |v| Δt
  double free_surface_threshold = 0;  // ∇·r under which a particle is not shifted; 0: d - 0.5
};

// How a band's inlet velocity varies across it; every profile is scaled so that its lattice mean
// is the band's velocity.
enum class InletProfile {
  kUniform,    // a plug
  kLaminar,    // u ∝ s (b − s), b the band's height, s from its lower edge: zero at both edges
  kWallLayer,  // zero at each edge that meets a wall, flat (no shear) at an edge another band shares
};

// One band of the inlet section, fed by one phase at one velocity (open_boundary.hpp).
struct InletBand {
  Box section;          // m: the band across the duct (y, and z in 3D); its x is ignored
  int phase = 0;        // index into SimulationConfig::phases (0 for one fluid)
  double velocity = 0;  // m/s along +x, > 0: the band's mean
  InletProfile profile = InletProfile::kUniform;
  // A fluctuating inlet (physics/inlet_fluctuation.hpp): u'_rms / U and the modes' central
  // period; 0: a steady inlet. One value per phase: every band of a phase gives the same.
  double fluctuation = 0;         // 1
  double fluctuation_period = 0;  // s
};

// Inlet and outlet buffers of a duct along x (physics/open_boundary.hpp). Off unless enabled.
struct OpenBoundaryConfig {
  bool enabled = false;
  double inlet_x = 0, outlet_x = 0;  // m: the planes; fluid blocks fill the duct between them
  int layers = 0;                    // buffer depth in dp; 0: ceil(2h/dp)
  // Parked particles per phase: its inlet buffer's count, plus this fraction of its particles
  // between the planes (what a change of holdup moves in or out of the duct).
  double spares = case_defaults::open_boundaries_spares;
  // Covering every fluid lattice point of the inlet section. Empty: an outlet only, for fluid
  // that reaches the duct from elsewhere (a junction, reservoirs); inlet_x then only parks fluid
  // that drifts upstream of it.
  std::vector<InletBand> inlet;
};

enum class IntegratorType { kVerlet, kSymplectic };

// Which exact or published answer a run is compared with (analysis/).
enum class ReferenceKind {
  kNone, kHydrostatic, kPoiseuille, kCouette, kDamBreakFront,
  kDroplet,         // a 2D drop at rest: the Laplace pressure jump σ/R
  kRayleighTaylor,  // the early growth rate of a perturbed heavy-over-light interface
  kDevelopedChannel,  // open boundaries: the fully developed laminar profile downstream of the inlet
};

struct ReferenceConfig {
  ReferenceKind kind = ReferenceKind::kNone;
  std::vector<double> sample_times;  // s; errors are evaluated at these times
  // Dam break: the column (width, height) the front data are scaled to, and the data itself.
  std::vector<std::array<double, 2>> front_data;  // (t s, x m)
  // Developed channel: the stretch of the duct compared (m); both 0: the last half before the outlet.
  double x_min = 0, x_max = 0;
};

struct SimulationConfig {
  bool two_phase() const { return phases.size() >= 2; }

  std::string name = case_defaults::case_spec_name;
  int dims = 2;
  double dp = 0.01;  // m
  KernelType kernel = KernelType::kWendlandC2;
  double coefh = case_defaults::smoothing_coef_h;

  // One fluid.
  double rho0 = 1000;      // kg/m³
  double c0 = 0;           // m/s; 0: from c0_factor
  double c0_factor = case_defaults::fluid_sound_speed_factor;  // c0 = c0_factor · sqrt(|g| · fluid height) when c0 == 0 (DualSPHysics coefsound)
  double gamma = case_defaults::fluid_gamma;
  ViscosityType viscosity = ViscosityType::kArtificial;
  double alpha = 0.01;     // artificial viscosity α
  double nu = 1e-6;        // laminar kinematic viscosity, m²/s
  double sps_smagorinsky = case_defaults::laminar_sps_viscosity_smagorinsky;  // C_s of the SPS stress
  double sps_blin = case_defaults::laminar_sps_viscosity_blin;              // C_I of the SPS stress
  DensityDiffusionType diffusion = DensityDiffusionType::kNone;
  double delta = case_defaults::density_diffusion_delta;

  // Two phases: both fluids (then rho0, c0, gamma, alpha, nu above are phase 0's copies).
  std::vector<PhaseConfig> phases;
  MultiphaseConfig multiphase;
  ShiftingConfig shifting;

  Vec3d gravity{0, -9.81, 0};  // body acceleration, m/s²

  std::vector<FluidBlock> fluid;
  std::vector<WallBlock> walls;
  std::vector<Container> containers;

  Box domain;                        // particles leaving it stop the run; periodic axes wrap on it
  std::array<bool, 3> periodic{};    // per axis

  IntegratorType integrator = IntegratorType::kVerlet;
  int verlet_corrector_steps = case_defaults::time_verlet_corrector_steps;  // N_s
  double cfl = case_defaults::time_cfl;
  double dt_fixed = 0;               // s; > 0 replaces the variable step
  double dt_min = 0;                 // s; 0: 1e-4 of the acoustic limit C_CFL h / c0 (run.cpp)
  double end_time = 1;               // s
  double output_interval = 0.1;      // s; 0: first and last frame only
  double max_density_error = case_defaults::stability_max_density_error;  // stop when |ρ/ρ0 - 1| exceeds it (fluid)
  long max_steps = 0;                // 0: no limit
  // The GPU's Verlet lists: their skin in units of h (0: the passes walk cells every step); < 0:
  // the backend's default (core/src/engine/cuda/neighbour_lists.cuh). A solver parameter that the
  // program sets (sph_bench_case --neighbour-skin), not a case field.
  double neighbour_skin = -1;

  ReferenceConfig reference;
  FlowRegimeConfig flow_regime;
  OpenBoundaryConfig open_boundary;
};

// Boundary layers a wall needs so that a fluid particle at the wall sees a full support (2h).
inline int default_wall_layers(double h, double dp) { return int(std::ceil(2.0 * h / dp - 1e-9)); }

// The buffer planes of a case with open boundaries (L = layers·dp, layers ≥ 1): what the scene
// builds the buffers from and the solvers recycle particles by.
inline OpenBoundaryPlanes open_boundary_planes(const SimulationConfig& cfg, double h) {
  const int layers = cfg.open_boundary.layers > 0 ? cfg.open_boundary.layers : default_wall_layers(h, cfg.dp);
  return {cfg.open_boundary.inlet_x, cfg.open_boundary.outlet_x, layers * cfg.dp};
}

// Each phase's inlet fluctuation from its bands (validate makes the bands of one phase agree).
inline InletFluctuation make_inlet_fluctuation(const SimulationConfig& cfg) {
  InletFluctuation f;
  for (const auto& b : cfg.open_boundary.inlet) {
    if (b.phase < 0 || b.phase >= kMaxPhases || !(b.fluctuation > 0)) continue;
    f.intensity[b.phase] = b.fluctuation;
    f.period[b.phase] = b.fluctuation_period;
  }
  return f;
}

}  // namespace sph
