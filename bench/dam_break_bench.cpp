// Throughput of the engine on the dam breaks DualSPHysics is compared on (docs/performance.md), printed as particle-steps
// per second (particles × steps / wall seconds).
//   sph_bench_dam_break [2d|3d|all] [--dp M] [--time S] [--steps N] [--threads N] [--device cpu|cuda|auto]
// 2D: a water column 1 m × 2 m at the left wall of a 4 m tank (bottom, left, right walls),
//     Wendland, h = 1.0·sqrt(2)·dp, Verlet (N_s = 40), α = 0.02, Fourtakas δ = 0.1, CFL 0.2,
//     c0 = 20·sqrt(g·2 m); 0.75 s at dp = 0.01 (the DualSPHysics comparison case).
// 3D: DualSPHysics' CaseDambreak: water 0.4 × 0.67 × 0.3 m in the corner of an open tank
//     1.6 × 0.67 × 0.4 m with a 0.12 × 0.12 × 0.45 m column at x = 0.9, y = 0.24; cubic spline,
//     h = 1.0·sqrt(3)·dp, Verlet (40), α = 0.1, Fourtakas δ = 0.1, c0 = 20·sqrt(g·0.3 m).
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_cli.hpp"
#include "sph/engine/device_name.hpp"
#include "sph/engine/run.hpp"
#include "dam_break_cases.hpp"

static int run_bench(int argc, char** argv) {
  std::string which = "all";
  double dp = 0, t = 0;
  long max_steps = 0;
  int layers = 0;
  sph::DeviceChoice device = sph::DeviceChoice::kCpu;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--dp" && i + 1 < argc) dp = std::atof(argv[++i]);
    else if (a == "--time" && i + 1 < argc) t = std::atof(argv[++i]);
    else if (a == "--threads" && i + 1 < argc) omp_set_num_threads(std::atoi(argv[++i]));
    else if (a == "--steps" && i + 1 < argc) max_steps = std::atol(argv[++i]);
    else if (a == "--layers" && i + 1 < argc) layers = std::atoi(argv[++i]);
    else if (a == "--device" && i + 1 < argc) {
      device = sph::device_choice_from_name(argv[++i]);
    }
    else if (a == "2d" || a == "3d" || a == "all") which = a;
    else {
      std::fprintf(stderr, "usage: %s [2d|3d|all] [--dp M] [--time S] [--steps N] [--threads N] [--device cpu|cuda|auto]\n",
                   argv[0]);
      return 2;
    }
  }
  std::printf("%-22s %10s %10s %8s %10s %10s %14s %s\n", "case", "dp_m", "particles", "steps",
              "t_end_s", "wall_s", "part_steps/s", "status");
  std::fflush(stdout);  // the header before any error on stderr, in a pipe too
  auto run = [&](const char* name, sph::SimulationConfig c) {
    c.max_steps = max_steps;
    if (layers > 0)
      for (auto& t : c.containers) t.layers = layers;
    sph::RunOptions opt;
    opt.device = device;
    opt.progress_interval_s = 1e9;  // no diagnostics during the timed run
    const sph::RunSummary s = sph::run_case(c, opt);
    std::printf(
        "%-22s %10.5g %10zu %8ld %10.4g %10.4g %14.4g %s on %s (%.1f steps/s, threads %d)\n", name,
        c.dp, s.particles, s.steps, s.t_end, s.wall_s, s.particle_steps_per_s,
        sph::run_status_name(s.status), s.device.c_str(), s.steps / s.wall_s,
        omp_get_max_threads());
    std::printf("  neighbours: %s\n", s.neighbour_search.c_str());
    if (s.failure)
      std::printf("  stopped by %s at t = %.4g s: %s (particle %lld)\n", s.failure->limit.c_str(),
                  s.failure_time.value_or(0), s.failure->message.c_str(), (long long)s.failure->particle);
    std::fflush(stdout);
  };
  if (which == "2d" || which == "all") run("dam_break_2d", sph::bench::dam_break_2d(dp > 0 ? dp : 0.01, t > 0 ? t : 0.75));
  if (which == "3d" || which == "all") run("dam_break_3d_column", sph::bench::dam_break_3d(dp > 0 ? dp : 0.0085, t > 0 ? t : 0.03));
  return 0;
}

int main(int argc, char** argv) { return sph::bench::guarded_main(run_bench, argc, argv); }
