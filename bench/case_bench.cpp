// The benchmark program: throughput of a case file of cases/, particle-steps per second, timed on
// any machine (the GPU machine has no gRPC, so no sphd). The dam breaks DualSPHysics is compared
// on are cases/dam_break_2d.yaml and dam_break_3d.yaml with their resolution and span set
// (bench/sets.txt names every benchmark run). Prints one line: case, particles, steps, simulated
// time, wall, particle-steps/s, steps/s, device, status, and the flow regime when the case
// measures it. A run stopped by the stability guard
// also prints where: the offending particle and the five largest density errors of the last frame.
// Then the run's largest density error and mass change (with open boundaries, of the fluid
// between the planes), a case's errors against its reference (the exact or published answer), and,
// for a case with flow_regime, the last frame's measures and the label of every output frame. --wall-limit S cancels the run after S wall seconds, so a call with a
// time limit still gets the summary of how far it went (status "cancelled").
// --steps N stops after N steps (a throughput sample of a long case); --threads N sets the CPU's
// OpenMP threads; --neighbour-skin S the GPU lists' skin in units of h (0: the cell walk).
//   sph_bench_case CASE.yaml [--set PATH=VALUE ...] [--device cpu|cuda|auto] [--out DIR] [--wall-limit S]
//                  [--steps N] [--threads N] [--neighbour-skin S]
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_cli.hpp"
#include "sph/engine/device_name.hpp"
#include "sph/driver/run.hpp"
#include "sph/caselib/case_file.hpp"

static int run_bench(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: sph_bench_case CASE.yaml [--set PATH=VALUE ...] [--device cpu|cuda|auto] [--out DIR] "
                 "[--wall-limit S] [--steps N] [--threads N] [--neighbour-skin S]\n");
    return 2;
  }
  auto spec = sph::caselib::load_case_file(argv[1]);
  sph::RunOptions opt;
  double wall_limit_s = 0;
  long max_steps = 0;
  double skin = -1;
  const auto whole = [&](int i, const char* flag) {
    char* end = nullptr;
    const long v = std::strtol(argv[i], &end, 10);
    if (*end || v < 1) throw std::invalid_argument(std::string(flag) + " wants a whole number >= 1, got " + argv[i]);
    return v;
  };
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--set" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--set wants PATH=VALUE, got " + kv);
      sph::caselib::set_field(spec, kv.substr(0, eq), kv.substr(eq + 1));
    } else if (a == "--device" && i + 1 < argc) {
      opt.device = sph::device_choice_from_name(argv[++i]);
    } else if (a == "--out" && i + 1 < argc) {
      opt.out_dir = argv[++i];
    } else if (a == "--wall-limit" && i + 1 < argc) {
      char* end = nullptr;
      wall_limit_s = std::strtod(argv[++i], &end);
      if (*end || !(wall_limit_s > 0)) throw std::invalid_argument(std::string("--wall-limit wants seconds > 0, got ") + argv[i]);
    } else if (a == "--steps" && i + 1 < argc) {
      max_steps = whole(++i, "--steps");
    } else if (a == "--neighbour-skin" && i + 1 < argc) {
      char* end = nullptr;
      skin = std::strtod(argv[++i], &end);
      if (*end || !(skin >= 0 && skin <= 2)) throw std::invalid_argument(std::string("--neighbour-skin wants 0 to 2 (h), got ") + argv[i]);
    } else if (a == "--threads" && i + 1 < argc) {
      omp_set_num_threads(int(whole(++i, "--threads")));
    } else {
      throw std::invalid_argument("unknown argument " + a);
    }
  }
  sph::SimulationConfig cfg = sph::caselib::to_config(spec);
  cfg.max_steps = max_steps;
  cfg.neighbour_skin = skin;
  // A progress line every 30 wall seconds (stderr), so a run cut short by a time limit still
  // says how far it got and how fast.
  struct LastFrame : sph::RunObserver {
    sph::Frame f;
    double next_report_s = 30, wall_limit_s = 0;
    std::atomic<bool> cancel{false};
    void on_frame(const sph::Frame& x) override { f = x; }
    void on_progress(const sph::Progress& p) override {
      if (wall_limit_s > 0 && p.wall_s >= wall_limit_s) cancel = true;
      if (p.wall_s < next_report_s) return;
      next_report_s += 30;
      std::fprintf(stderr, "  at %.0f s wall: t = %.4g s of %.4g, step %ld, %.4g particle-steps/s, max |rho/rho0 - 1| %.4f\n",
                   p.wall_s, p.time, p.end_time, p.step, p.particle_steps_per_s, p.max_density_error);
    }
  } last;
  last.wall_limit_s = wall_limit_s;
  opt.cancel = &last.cancel;
  const sph::RunSummary s = sph::run_case(cfg, opt, &last);
  std::printf("%-22s %10s %9s %9s %9s %12s %10s %s\n", "case", "particles", "steps", "t_end_s", "wall_s",
              "p_steps_s", "steps_s", "device / status / regime");
  std::printf(
      "%-22s %10zu %9ld %9.4g %9.4g %12.4g %10.1f %s / %s / %s\n", cfg.name.c_str(), s.particles, s.steps,
      s.t_end, s.wall_s, s.wall_s > 0 ? double(s.particles) * double(s.steps) / s.wall_s : 0.0,
      s.wall_s > 0 ? s.steps / s.wall_s : 0.0, s.device.c_str(), sph::run_status_name(s.status),
      s.regime.empty() ? "-" : s.regime.c_str());
  std::printf("  neighbours: %s\n", s.neighbour_search.c_str());
  // With open boundaries the fluid between the planes is fed and drained, not conserved: its
  // change is what the inlet let in less what the outlet let out, and the line says so.
  std::printf("  max |rho/rho0 - 1| %.4f, %s %+.3f %%, governing dt limit %s\n", s.max_density_error,
              cfg.open_boundary.enabled ? "fluid mass between the planes (inflow less outflow)" : "mass",
              s.initial_mass > 0 ? 100 * (s.final_mass / s.initial_mass - 1) : 0.0, s.governing_dt_limit.c_str());
  // A case with a reference (an exact or published answer): what the run measured against it.
  if (!s.errors.empty()) {
    std::printf("  reference:");
    for (const auto& [name, value] : s.errors) std::printf(" %s %.4g", name.c_str(), value);
    std::printf("\n");
  }
  if (s.regime_measures) {
    const sph::RegimeMeasures& m = *s.regime_measures;
    std::printf("  regime %s (%s): holdup %.3f, interface mean %.3g m std %.3g m slope %.3g wavelength %.3g m, "
                "regions %d/%d, largest %.3f/%.3f, drops %zu/%zu, bridged %.3f, annular %.3f\n",
                s.regime.c_str(), s.regime_reason.c_str(), m.holdup_heavy, m.interface_mean, m.interface_std,
                m.interface_slope, m.interface_wavelength, m.regions[0], m.regions[1], m.largest_share[0],
                m.largest_share[1], m.drop_diameters[0].size(), m.drop_diameters[1].size(), m.bridged_share,
                m.annular_share);
    std::printf("  labels:");
    for (const auto& [t, label] : s.regime_history) std::printf(" %.2g:%s", t, label.c_str());
    std::printf("\n");
  }
  if (s.failure) {
    std::printf("  stopped by %s: %s\n", s.failure->limit.c_str(), s.failure->message.c_str());
    const sph::Frame& f = last.f;
    auto rho0 = [&](std::size_t i) {
      return cfg.two_phase() && !f.phase.empty() ? cfg.phases[std::size_t(f.phase[i])].rho0 : cfg.rho0;
    };
    auto show = [&](const char* what, std::size_t i) {
      std::printf("  %s: slot %u type %d phase %d at (%.5g, %.5g, %.5g) m, v (%.3g, %.3g, %.3g) m/s, rho/rho0 - 1 = %.4f\n",
                  what, f.id.empty() ? unsigned(i) : f.id[i], f.kind[i], f.phase.empty() ? 0 : f.phase[i], f.pos[3 * i],
                  f.pos[3 * i + 1], f.pos[3 * i + 2], f.vel[3 * i], f.vel[3 * i + 1], f.vel[3 * i + 2],
                  f.rho[i] / rho0(i) - 1);
    };
    for (std::size_t i = 0; i < f.n; ++i)
      if ((f.id.empty() ? long(i) : long(f.id[i])) == s.failure->particle) show("offending particle (last frame)", i);
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < f.n; ++i)
      if (f.kind[i] == 1) order.push_back(i);
    const std::size_t top = std::min<std::size_t>(5, order.size());
    std::partial_sort(order.begin(), order.begin() + long(top), order.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(f.rho[a] / rho0(a) - 1) > std::abs(f.rho[b] / rho0(b) - 1);
    });
    for (std::size_t k = 0; k < top; ++k) show("largest density error", order[k]);
  }
  if (s.status == sph::RunStatus::kCancelled)
    std::printf("  cancelled at the --wall-limit of %.0f s\n", wall_limit_s);
  return s.status == sph::RunStatus::kCompleted ? 0 : 1;
}

int main(int argc, char** argv) { return sph::bench::guarded_main(run_bench, argc, argv); }
