// sphctl: the command-line client. This build has the local commands (no daemon needed):
//   sphctl run --local CASE --out DIR [--set PATH=VALUE ...] [--json] [--plain]
//   sphctl validate CASE [--set PATH=VALUE ...]
// Exit codes (docs/cli.md): 0 completed; 1 the run stopped (stability guard) or was cancelled;
// 2 bad command line or bad case; 3 internal error (I/O, out of memory).
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "progress_display.hpp"
#include "sph/engine/run.hpp"
#include "sph/io/summary_json.hpp"
#include "sph/spec/case_file.hpp"

namespace {

std::atomic<bool> g_cancel{false};  // set by SIGINT/SIGTERM only; read by the run loop
extern "C" void on_signal(int) { g_cancel.store(true); }

sph::v1::CaseSpec load_with_overrides(const std::string& path, const std::vector<std::string>& sets) {
  auto c = sph::spec::load_case_file(path);
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos)
      throw sph::spec::CaseError({{s, "", "--set takes PATH=VALUE, e.g. particle_spacing=0.02"}});
    sph::spec::set_field(c, s.substr(0, eq), s.substr(eq + 1));
  }
  return c;
}

void print_case_errors(const sph::spec::CaseError& e, const std::string& file, bool json) {
  if (json) {
    nlohmann::json j;
    j["status"] = "invalid_case";
    j["file"] = file;
    for (const auto& f : e.errors()) j["errors"].push_back({{"path", f.path}, {"value", f.value}, {"reason", f.reason}});
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::fprintf(stderr, "%s: the case is not valid:\n", file.c_str());
  for (const auto& f : e.errors()) std::fprintf(stderr, "  %s\n", f.to_string().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphctl: run and manage SPH simulations"};
  app.require_subcommand(1);

  std::string case_path, out_dir;
  std::vector<std::string> sets;
  bool local = false, json = false, plain = false;
  std::string device = "auto";
  int threads = 0;
  double checkpoint_every = 0;
  bool resume = false;

  auto* run = app.add_subcommand("run", "Run a case");
  run->add_option("case", case_path, "Case file (YAML or JSON)")->required();
  run->add_flag("--local", local, "Run the engine in this process (no daemon)");
  run->add_option("--out,-o", out_dir, "Output directory (frames.h5, frames.xdmf, summary.json)");
  run->add_option("--set", sets, "Override a field: PATH=VALUE (repeatable)");
  run->add_flag("--json", json, "Print the summary as JSON on stdout");
  run->add_flag("--plain", plain, "Plain progress lines even on a terminal");
  run->add_option("--device", device, "auto (GPU when present), cpu or cuda")
      ->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  run->add_option("--threads", threads, "CPU threads (0: all)")->check(CLI::Range(0, 1024));
  run->add_option("--checkpoint-every", checkpoint_every, "Write DIR/checkpoint.h5 every this many wall seconds")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--resume", resume, "Go on from DIR/checkpoint.h5 if there is one");

  auto* val = app.add_subcommand("validate", "Check a case file and print what is wrong");
  val->add_option("case", case_path, "Case file (YAML or JSON)")->required();
  val->add_option("--set", sets, "Override a field: PATH=VALUE (repeatable)");
  val->add_flag("--json", json, "Print the result as JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*val) {
      const auto c = load_with_overrides(case_path, sets);
      const auto cfg = sph::spec::to_config(c);
      if (json) std::cout << nlohmann::json{{"status", "valid"}, {"name", cfg.name}}.dump() << "\n";
      else std::printf("%s: valid (%s, %dD, dp = %g m, end_time = %g s)\n", case_path.c_str(), cfg.name.c_str(),
                       cfg.dims, cfg.dp, cfg.end_time);
      return 0;
    }
    if (!local) {
      std::fprintf(stderr, "sphctl run: this build has no daemon client yet; use --local to run here\n");
      return 2;
    }
    const auto spec = load_with_overrides(case_path, sets);
    const sph::SimulationConfig cfg = sph::spec::to_config(spec);
    if (out_dir.empty()) out_dir = "runs/" + cfg.name;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    sph::cli::ProgressDisplay display(json ? stderr : stdout, plain);
    sph::RunOptions opt;
    opt.out_dir = out_dir;
    opt.cancel = &g_cancel;
    opt.threads = threads;
    opt.checkpoint_interval_s = checkpoint_every;
    opt.resume = resume;
    opt.device = device == "cpu" ? sph::DeviceChoice::kCpu
                 : device == "cuda" ? sph::DeviceChoice::kCuda : sph::DeviceChoice::kAuto;
    const sph::RunSummary s = sph::run_case(cfg, opt, &display);
    display.finish();
    if (json) {
      std::cout << sph::summary_json(s) << "\n";
    } else {
      std::printf("status: %s\n", s.status.c_str());
      if (s.resumed_from) std::printf("resumed from: t = %.6g s\n", *s.resumed_from);
      if (s.failure) std::printf("stopped by: %s (%s)\n", s.failure->limit.c_str(), s.failure->message.c_str());
      std::printf("device: %s\n", s.device.c_str());
      std::printf("particles: %zu (fluid %zu)  steps: %ld  t_end: %.6g s  wall: %.2f s  particle-steps/s: %.4g\n",
                  s.particles, s.fluid_particles, s.steps, s.t_end, s.wall_s, s.particle_steps_per_s);
      std::printf("max |rho/rho0 - 1|: %.3e  governing dt limit: %s\n", s.max_density_error,
                  s.governing_dt_limit.c_str());
      for (const auto& [k, v] : s.errors) std::printf("error %s: %.6g\n", k.c_str(), v);
      const auto abs_out = std::filesystem::absolute(out_dir).lexically_normal().string();
      std::printf("summary: %s/summary.json\n", abs_out.c_str());
      std::printf("ParaView: open %s/frames.xdmf\n", abs_out.c_str());
    }
    return s.status == "completed" ? 0 : 1;
  } catch (const sph::spec::CaseError& e) {
    print_case_errors(e, case_path, json);
    return 2;
  } catch (const std::invalid_argument& e) {
    // The scene itself does not fit (e.g. a periodic axis too short for the support).
    print_case_errors(sph::spec::CaseError({{"", "", e.what()}}), case_path, json);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphctl: %s\n", e.what());
    return 3;
  }
}
