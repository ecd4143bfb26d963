// Throughput of the two-phase engine, particle-steps per second: a 2D periodic duct of oil over
// water (docs/ducts.md: D = 10 mm, oil 840 kg/m³ at 0.25 m/s over water 998 kg/m³ at 0.20 m/s,
// artificial viscosity α 0.045 / 0.01, gravity -9.81 in y), with surface tension (σ = 0.03 N/m)
// and shifting, or with both off, to show what they cost.
//   sph_bench_two_phase [--dp M] [--length M] [--time S] [--steps N] [--terms on|off|both]
//                       [--integrator symplectic|verlet] [--threads N] [--device cpu|cuda|auto]
// Defaults: dp 1e-4 (100 across), length 0.1 m: 100,000 fluid particles.
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_cli.hpp"
#include "sph/engine/device_name.hpp"
#include "sph/engine/run.hpp"

namespace {

sph::SimulationConfig duct(double dp, double length, double end_time, bool terms, sph::IntegratorType integ) {
  sph::SimulationConfig c;
  c.name = terms ? "duct_2d_tension_shifting" : "duct_2d_plain";
  c.dims = 2;
  c.dp = dp;
  c.kernel = sph::KernelType::kWendlandC2;
  c.coefh = 1.2;
  const double D = 0.01;
  c.gravity = {0, -9.81, 0};
  c.phases = {{"water", 998, 0, 7, 0.01, 0}, {"oil", 840, 0, 7, 0.045, 0}};
  c.rho0 = 998;
  c.alpha = 0.01;
  c.c0_factor = 10;
  c.viscosity = sph::ViscosityType::kArtificial;
  c.diffusion = sph::DensityDiffusionType::kFourtakas;
  c.delta = 0.1;
  if (terms) {
    c.multiphase.surface_tension = 0.03;
    c.shifting.mode = sph::ShiftingMode::kFull;
  }
  sph::FluidBlock water, oil;
  water.box.max = {length, D / 2, 0};
  water.velocity = {0.20, 0, 0};
  water.phase = 0;
  oil.box.min = {0, D / 2, 0};
  oil.box.max = {length, D, 0};
  oil.velocity = {0.25, 0, 0};
  oil.phase = 1;
  c.fluid = {water, oil};
  sph::Container pipe;
  pipe.inner.max = {length, D, 0};
  pipe.sides = {false, false, true, true, false, false};
  c.containers.push_back(pipe);
  c.domain.min = {0, -0.5 * D, 0};
  c.domain.max = {length, 1.5 * D, 0};
  c.periodic = {true, false, false};
  c.integrator = integ;
  c.cfl = 0.2;
  c.end_time = end_time;
  c.output_interval = 0;
  c.max_density_error = 0.1;
  return c;
}

}  // namespace

static int run_bench(int argc, char** argv) {
  double dp = 1e-4, length = 0.1, t = 0.02;
  long max_steps = 0;
  std::string terms = "both";
  sph::IntegratorType integ = sph::IntegratorType::kSymplectic;
  sph::DeviceChoice device = sph::DeviceChoice::kCpu;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dp" && i + 1 < argc) dp = std::atof(argv[++i]);
    else if (a == "--length" && i + 1 < argc) length = std::atof(argv[++i]);
    else if (a == "--time" && i + 1 < argc) t = std::atof(argv[++i]);
    else if (a == "--steps" && i + 1 < argc) max_steps = std::atol(argv[++i]);
    else if (a == "--terms" && i + 1 < argc) terms = argv[++i];
    else if (a == "--integrator" && i + 1 < argc)
      integ = std::string(argv[++i]) == "verlet" ? sph::IntegratorType::kVerlet : sph::IntegratorType::kSymplectic;
    else if (a == "--threads" && i + 1 < argc) omp_set_num_threads(std::atoi(argv[++i]));
    else if (a == "--device" && i + 1 < argc) {
      device = sph::device_choice_from_name(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: %s [--dp M] [--length M] [--time S] [--steps N] [--terms on|off|both] "
                   "[--integrator symplectic|verlet] [--threads N] [--device cpu|cuda|auto]\n",
                   argv[0]);
      return 2;
    }
  }
  std::printf("%-26s %10s %10s %8s %10s %10s %14s %s\n", "case", "dp_m", "particles", "steps", "t_end_s", "wall_s",
              "part_steps/s", "status");
  std::fflush(stdout);  // the header before any error on stderr, in a pipe too
  for (bool on : {true, false}) {
    if ((on && terms == "off") || (!on && terms == "on")) continue;
    sph::SimulationConfig c = duct(dp, length, t, on, integ);
    c.max_steps = max_steps;
    sph::RunOptions opt;
    opt.device = device;
    opt.progress_interval_s = 1e9;
    const sph::RunSummary s = sph::run_case(c, opt);
    std::printf("%-26s %10.5g %10zu %8ld %10.4g %10.4g %14.4g %s on %s (%.1f steps/s, limit %s)\n",
                c.name.c_str(), c.dp, s.particles, s.steps, s.t_end, s.wall_s,
                s.particle_steps_per_s, sph::run_status_name(s.status), s.device.c_str(),
                s.steps / s.wall_s, s.governing_dt_limit.c_str());
    std::printf("  neighbours: %s\n", s.neighbour_search.c_str());
    if (s.failure) std::printf("  stopped by %s: %s\n", s.failure->limit.c_str(), s.failure->message.c_str());
    std::fflush(stdout);
  }
  return 0;
}

int main(int argc, char** argv) { return sph::bench::guarded_main(run_bench, argc, argv); }
