// sphctl: the command-line client (docs/cli.md has every command and option).
// Local (no daemon):
//   sphctl run --local CASE --out DIR [--set PATH=VALUE ...] [--json] [--plain]
//   sphctl validate CASE [--set PATH=VALUE ...]
//   sphctl study CASE --vary PATH=V1,V2,... --error NAME [--out DIR] [--set ...] [--json]
// Through sphd (--server, SPH_SERVER; --token, SPH_TOKEN):
//   sphctl submit CASE [--watch] | run CASE | sweep SPEC | sweep CASE --vary P=V1,V2 | watch JOB
//   sphctl list | show ID | cancel JOB | fetch JOB -o DIR | regime-map SWEEP
// Exit codes: 0 completed; 1 the run stopped (stability guard) or was cancelled; 2 bad command
// line or bad case; 3 internal error (I/O, out of memory); 4 the daemon cannot be reached or is
// shutting down; 5 the daemon refused (unknown job, wrong state, queue full, token).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fstream>

#include <google/protobuf/util/message_differencer.h>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "completion.hpp"
#include "progress_display.hpp"
#include "remote_options.hpp"
#ifdef SPH_HAVE_GRPC_CLIENT
#include "remote_commands.hpp"
#endif
#include "sph/engine/device_name.hpp"
#include "sph/driver/run.hpp"
#include "sph/io/summary_json.hpp"
#include "sph/caselib/admission.hpp"
#include "sph/caselib/case_file.hpp"
#include "sph/caselib/study.hpp"
#include "sph/version.hpp"

namespace {

std::atomic<bool> g_cancel{false};  // set by SIGINT/SIGTERM only; read by the run loop
extern "C" void on_signal(int) { g_cancel.store(true); }

sph::v1::CaseSpec load_with_overrides(const std::string& path, const std::vector<std::string>& sets,
                                      sph::caselib::CaseLocations* where_out = nullptr) {
  sph::caselib::CaseLocations local;
  sph::caselib::CaseLocations& where = where_out ? *where_out : local;
  sph::caselib::CaseWarnings warnings;
  auto c = sph::caselib::load_case_file(path, &where, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "%s: %s\n", path.c_str(), w.to_string().c_str());
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos)
      throw sph::caselib::CaseError({{s, "", "--set takes PATH=VALUE, e.g. particle_spacing=0.02"}});
    sph::caselib::set_field(c, s.substr(0, eq), s.substr(eq + 1));
    // An overridden field's value is not the one in the file: its errors name no line.
    const std::string p = s.substr(0, eq);
    for (auto it = where.lower_bound(p); it != where.end() && it->first.compare(0, p.size(), p) == 0;)
      it = where.erase(it);
  }
  // Every problem at once, each at its line in the file (the daemon checks the same rules again).
  auto errors = sph::caselib::validate(c);
  if (!errors.empty()) {
    sph::caselib::locate(errors, where);
    throw sph::caselib::CaseError(std::move(errors));
  }
  return c;
}

// The case as sphd would admit it (its rules, then `limits`), every error at its line in the file.
sph::SimulationConfig admitted(const std::string& path, const std::vector<std::string>& sets,
                               const sph::caselib::AdmissionLimits& limits, sph::v1::CaseSpec* spec_out = nullptr) {
  sph::caselib::CaseLocations where;
  const auto c = load_with_overrides(path, sets, &where);
  if (spec_out) *spec_out = c;
  try {
    return sph::caselib::admit_case(c, limits).config;
  } catch (const sph::caselib::CaseError& e) {
    auto errors = e.errors();
    sph::caselib::locate(errors, where);
    throw sph::caselib::CaseError(std::move(errors));
  }
}

void print_case_errors(const sph::caselib::CaseError& e, const std::string& file, bool json) {
  if (json) {
    nlohmann::json j;
    j["status"] = "invalid_case";
    j["file"] = file;
    for (const auto& f : e.errors()) {
      nlohmann::json x = {{"path", f.path}, {"value", f.value}, {"reason", f.reason}};
      if (f.line > 0) x["line"] = f.line, x["column"] = f.column;
      j["errors"].push_back(std::move(x));
    }
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::fprintf(stderr, "%s: the case is not valid:\n", file.c_str());
  for (const auto& f : e.errors()) std::fprintf(stderr, "  %s\n", f.to_string().c_str());
}

int run_study_command(const std::string& case_path, const std::vector<std::string>& sets, const std::string& vary,
                      const std::string& error_name, std::string out_dir, sph::DeviceChoice device, int threads,
                      bool json, bool plain) {
  const auto base = load_with_overrides(case_path, sets);
  sph::caselib::StudyOptions opt;
  const auto eq = vary.find('=');
  if (eq == std::string::npos || eq + 1 >= vary.size())
    throw sph::caselib::CaseError({{"--vary", vary, "takes PATH=V1,V2,..., e.g. particle_spacing=1e-4,5e-5"}});
  opt.parameter = vary.substr(0, eq);
  std::stringstream list(vary.substr(eq + 1));
  for (std::string v; std::getline(list, v, ',');)
    if (!v.empty()) opt.values.push_back(v);
  opt.error = error_name;
  if (out_dir.empty()) out_dir = "runs/" + sph::caselib::to_config(base).name + "_study";
  opt.out_dir = out_dir;
  opt.run.device = device;
  opt.run.threads = threads;
  opt.run.cancel = &g_cancel;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  sph::cli::ProgressDisplay display(json ? stderr : stdout, plain);
  const auto r = sph::caselib::run_study(base, opt, &display);
  display.finish();
  if (json) {
    nlohmann::json j;
    j["parameter"] = opt.parameter;
    j["error"] = opt.error;
    j["order"] = r.order;
    j["error_per_wall_slope"] = r.error_per_wall_slope;
    j["csv"] = r.csv_path;
    j["svg"] = r.svg_path;
    for (const auto& p : r.points)
      j["points"].push_back({{"value", p.value},
                             {"status", sph::run_status_name(p.summary.status)},
                             {"particles", p.summary.particles},
                             {"steps", p.summary.steps},
                             {"wall_s", p.summary.wall_s},
                             {"error", p.error}});
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("%-14s %-10s %10s %8s %10s %12s\n", opt.parameter.c_str(), "status", "particles", "steps", "wall_s",
                opt.error.c_str());
    for (const auto& p : r.points)
      std::printf("%-14s %-10s %10zu %8ld %10.2f %12.5g\n", p.value.c_str(),
                  sph::run_status_name(p.summary.status), p.summary.particles, p.summary.steps,
                  p.summary.wall_s, p.error);
    std::printf("observed order: %.3f   d log error / d log wall time: %.3f\n", r.order, r.error_per_wall_slope);
    std::printf("table: %s\nplot: %s\n", r.csv_path.c_str(), r.svg_path.c_str());
  }
  bool all = true;
  for (const auto& p : r.points) all = all && p.summary.status == sph::RunStatus::kCompleted;
  return all ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sphctl: run and manage SPH simulations"};
  app.set_version_flag("--version", std::string("sphctl ") + sph::kVersion + " (commit " + sph::kCommit + ")");
  app.require_subcommand(1);

  std::string case_path, out_dir;
  std::vector<std::string> sets;
  bool local = false, json = false, plain = false;
  std::string device = "auto";
  int threads = 0;
  double checkpoint_every = 0;
  bool resume = false;

  // --device of the commands that run a case (locally, or on the daemon).
  auto device_option = [&](CLI::App* c, const char* help) {
    c->add_option("--device", device, help)->check(CLI::IsMember({"auto", "cpu", "cuda"}));
  };
  auto* run = app.add_subcommand("run", "Run a case: through sphd (submit, watch, fetch into --out), or here with --local");
  run->add_option("case", case_path, "Case file (YAML or JSON)")->required();
  run->add_flag("--local", local, "Run the engine in this process (no daemon)");
  run->add_option("--out,-o", out_dir, "Output directory (frames.h5, frames.xdmf, summary.json)");
  run->add_option("--set", sets, "Override a field: PATH=VALUE (repeatable)");
  run->add_flag("--json", json, "Print the summary as JSON on stdout");
  run->add_flag("--plain", plain, "Plain progress lines even on a terminal");
  device_option(run, "auto (GPU when present), cpu or cuda");
  run->add_option("--threads", threads, "CPU threads (0: all)")->check(CLI::Range(0, 1024));
  run->add_option("--checkpoint-every", checkpoint_every, "Write DIR/checkpoint.h5 every this many wall seconds")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--resume", resume, "Go on from DIR/checkpoint.h5 if there is one");

  auto* val = app.add_subcommand("validate", "Check a case file and print what is wrong");
  val->add_option("case", case_path, "Case file (YAML or JSON)")->required();
  val->add_option("--set", sets, "Override a field: PATH=VALUE (repeatable)");
  val->add_flag("--json", json, "Print the result as JSON");
  bool resolved = false;
  val->add_flag("--resolved", resolved, "Print the case with every expression worked out (JSON), as sphd stores it");

  auto* upgrade = app.add_subcommand("upgrade", "Rewrite a case file to the current case format (older names replaced)");
  upgrade->add_option("case", case_path, "Case file (YAML)")->required();
  std::string upgrade_out;
  upgrade->add_option("-o,--out", upgrade_out, "Write the upgraded file here instead of over the case file");

  std::string vary, error_name;
  auto* study = app.add_subcommand("study", "Run a case at several values of one field (a resolution study)");
  study->add_option("case", case_path, "Case file (YAML or JSON) with a reference")->required();
  study->add_option("--vary", vary, "PATH=V1,V2,... e.g. particle_spacing=1e-4,5e-5,2.5e-5")->required();
  study->add_option("--error", error_name, "The summary error to compare, e.g. velocity_rel_l2")->required();
  study->add_option("--out,-o", out_dir, "Output directory (study.csv, study.svg, point_N/)");
  study->add_option("--set", sets, "Override a field of every point: PATH=VALUE (repeatable)");
  study->add_flag("--json", json, "Print the result as JSON on stdout");
  study->add_flag("--plain", plain, "Plain progress lines even on a terminal");
  device_option(study, "auto (GPU when present), cpu or cuda");
  study->add_option("--threads", threads, "CPU threads (0: all)")->check(CLI::Range(0, 1024));

  // The daemon's commands.
  sph::cli::RemoteOptions remote;
  const char* env_server = std::getenv("SPH_SERVER");
  const char* env_token = std::getenv("SPH_TOKEN");
  remote.server = env_server && *env_server ? env_server : "127.0.0.1:50051";
  remote.token = env_token ? env_token : "";
  std::string token_file;
  auto remote_flags = [&](CLI::App* c) {
    c->add_option("--server", remote.server, "sphd's host:port (default: SPH_SERVER or 127.0.0.1:50051)");
    c->add_option("--token", remote.token, "Bearer token (default: SPH_TOKEN)");
    c->add_option("--token-file", token_file, "File holding the bearer token");
    c->add_option("--tls-ca", remote.tls_ca, "PEM root certificates: connect with TLS");
    c->add_flag("--tls", remote.tls, "Connect with TLS, trusting the system's roots");
    c->add_flag("--json", json, "Machine-readable output on stdout");
  };
  int priority = 0;
  std::string label, fetch_dir;
  sph::v1::ClusterRequest cluster;
  std::string partition, account, qos, time_limit;
  // What a job asks of a daemon's Slurm cluster; each left unset takes the daemon's setting.
  auto cluster_flags = [&](CLI::App* c) {
    c->add_option("--partition", partition, "Slurm partition (a daemon with the Slurm backend)");
    c->add_option("--account", account, "Slurm account");
    c->add_option("--qos", qos, "Slurm QOS");
    c->add_option("--time-limit", time_limit, "Slurm time limit, e.g. 4:00:00 or 1-00:00:00");
  };
  bool watch = false;
  long frame_budget = 0;
  double reconnect_s = 120;
  auto* submit = app.add_subcommand("submit", "Queue a case on sphd (prints the job id)");
  submit->add_option("case", case_path, "Case file (YAML or JSON)")->required();
  submit->add_option("--set", sets, "Override a field: PATH=VALUE (repeatable)");
  submit->add_option("--priority", priority, "Higher runs first (default 0)");
  device_option(submit, "auto (a GPU when the daemon has one), cpu or cuda");
  submit->add_option("--label", label, "Free text shown by list");
  submit->add_flag("--watch,-w", watch, "Follow the job to its end");
  submit->add_option("--fetch", fetch_dir, "With --watch: fetch the result files into this folder at the end");
  submit->add_flag("--plain", plain, "Plain progress lines even on a terminal");
  cluster_flags(submit);
  remote_flags(submit);
  run->add_option("--server", remote.server, "Without --local: sphd's host:port");
  run->add_option("--token", remote.token, "Without --local: bearer token (default: SPH_TOKEN)");
  run->add_option("--priority", priority, "Without --local: higher runs first");
  cluster_flags(run);

  std::string sweep_file;
  std::vector<std::string> varies;
  std::string study_error;
  auto* sweep = app.add_subcommand("sweep", "Queue one job per point of a grid or list over a base case");
  sweep->add_option("spec", sweep_file, "A sweep file (case, grid or points), or a case file with --vary")->required();
  sweep->add_option("--vary", varies, "With a case file: PATH=V1,V2,... one grid axis (repeatable)");
  sweep->add_option("--set", sets, "With a case file: override a field of every point");
  sweep->add_option("--study-error", study_error, "Compare this summary error across the points (observed order)");
  sweep->add_option("--priority", priority, "Higher runs first");
  device_option(sweep, "auto (a GPU when the daemon has one), cpu or cuda");
  sweep->add_option("--label", label, "Free text shown by list");
  sweep->add_flag("--watch,-w", watch, "Wait for every job and print the totals");
  cluster_flags(sweep);
  remote_flags(sweep);

  std::string job_id;
  auto* watch_cmd = app.add_subcommand("watch", "Follow a job: progress bar with ETA, log lines, the result");
  watch_cmd->add_option("job", job_id, "Job id")->required();
  watch_cmd->add_flag("--plain", plain, "Plain progress lines even on a terminal");
  watch_cmd->add_option("--reconnect-timeout", reconnect_s, "Seconds to keep reconnecting to a daemon that went away");
  watch_cmd->add_option("--frames", frame_budget, "Also take frames of up to this many particles (a line per frame)")
      ->check(CLI::NonNegativeNumber);
  remote_flags(watch_cmd);
  std::vector<std::string> states;
  std::string sweep_id;
  int limit = 100;
  auto* list = app.add_subcommand("list", "List jobs, newest first");
  list->add_option("--state", states, "Only these states: queued, running, completed, failed, cancelled");
  list->add_option("--sweep", sweep_id, "Only this sweep's jobs");
  list->add_option("--limit", limit, "At most this many (default 100)");
  remote_flags(list);
  auto* show = app.add_subcommand("show", "A job's record and result, or a sweep's totals (ids s...)");
  show->add_option("id", job_id, "Job or sweep id")->required();
  remote_flags(show);
  auto* cancel = app.add_subcommand("cancel", "Cancel a queued or running job");
  cancel->add_option("job", job_id, "Job id")->required();
  remote_flags(cancel);
  std::string map_x, map_y;
  bool linear = false;
  auto* regime_map = app.add_subcommand("regime-map", "A flow-pattern map of a sweep: regime_map.csv and .svg");
  regime_map->add_option("sweep", sweep_id, "Sweep id")->required();
  regime_map->add_option("--x", map_x, "The field on the x axis (default: the sweep's first override)");
  regime_map->add_option("--y", map_y, "The field on the y axis (default: its second)");
  regime_map->add_option("--out,-o", out_dir, "Folder to write into (default: ./SWEEP)");
  regime_map->add_flag("--linear", linear, "Linear axes (default: log-log)");
  std::string map_x_label, map_y_label;
  regime_map->add_option("--x-label", map_x_label, "The x axis' name (default: the sweep's title of the field, e.g. 'oil velocity (m/s)')");
  regime_map->add_option("--y-label", map_y_label, "The y axis' name (default: the sweep's title of the field)");
  std::string map_reference;
  regime_map->add_option("--reference", map_reference,
                         "A published map's transition lines to draw beneath the points (JSON: {name, lines: [{label, "
                         "points: [[x, y], ...]}]}, in the two fields' units)");
  remote_flags(regime_map);
  std::vector<std::string> names;
  auto* fetch = app.add_subcommand("fetch", "Download a job's result files");
  fetch->add_option("job", job_id, "Job id")->required();
  fetch->add_option("--out,-o", out_dir, "Folder to write into (default: ./JOB)");
  fetch->add_option("--file", names, "Only this file (repeatable): frames.h5, frames.xdmf, summary.json, job.log");
  remote_flags(fetch);
  std::string shell;
  auto* completion = app.add_subcommand("completion", "Print a shell completion script (bash)");
  completion->add_option("shell", shell, "The shell: bash")->required()->check(CLI::IsMember({"bash"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*completion) {
      std::cout << sph::cli::bash_completion(app);
      return 0;
    }
    if (*upgrade) {
      std::ifstream in(case_path);
      if (!in) throw sph::caselib::CaseError({{"", case_path, "cannot open the case file"}});
      std::stringstream text;
      text << in.rdbuf();
      sph::caselib::CaseWarnings warnings;
      const auto before = sph::caselib::parse_case(text.str(), nullptr, &warnings);
      const std::string upgraded = sph::caselib::upgraded_case_text(text.str(), warnings);
      // The upgraded file must say the same case, with nothing left to upgrade.
      sph::caselib::CaseWarnings left;
      auto after = sph::caselib::parse_case(upgraded, nullptr, &left);
      after.clear_case_format();
      auto was = before;
      was.clear_case_format();
      if (!left.empty() || !google::protobuf::util::MessageDifferencer::Equals(after, was))
        throw std::runtime_error("upgrade: the rewritten file would not read as the same case; left as it is");
      const std::string target = upgrade_out.empty() ? case_path : upgrade_out;
      std::ofstream(target) << upgraded;
      std::printf("%s: %zu name%s replaced, case_format %d\n", target.c_str(), warnings.size(),
                  warnings.size() == 1 ? "" : "s", sph::caselib::kCaseFormat);
      return 0;
    }
    if (*val) {
      // The rules sphd applies before it queues a case, with its default limits.
      sph::v1::CaseSpec spec;
      const auto cfg = admitted(case_path, sets, sph::caselib::AdmissionLimits{}, &spec);
      if (resolved) {
        std::cout << sph::caselib::to_json(spec) << "\n";
        return 0;
      }
      if (json) std::cout << nlohmann::json{{"status", "valid"}, {"name", cfg.name}}.dump() << "\n";
      else std::printf("%s: valid (%s, %dD, dp = %g m, end_time = %g s)\n", case_path.c_str(), cfg.name.c_str(),
                       cfg.dims, cfg.dp, cfg.end_time);
      return 0;
    }
    const auto device_choice = sph::device_choice_from_name(device);
    if (*study) return run_study_command(case_path, sets, vary, error_name, out_dir, device_choice, threads, json, plain);
    const bool remote_command = *submit || *sweep || *watch_cmd || *list || *show || *cancel || *fetch || *regime_map ||
                                (*run && !local);
    if (remote_command) {
#ifdef SPH_HAVE_GRPC_CLIENT
      if (!token_file.empty()) {
        std::ifstream f(token_file);
        if (!f) throw sph::caselib::CaseError({{"--token-file", token_file, "cannot read the file"}});
        std::getline(f, remote.token);
      }
      remote.json = json;
      remote.plain = plain;
      sph::cli::WatchOptions wopt;
      wopt.reconnect_timeout_s = reconnect_s;
      wopt.frame_budget = frame_budget;
      if (!partition.empty()) cluster.set_partition(partition);
      if (!account.empty()) cluster.set_account(account);
      if (!qos.empty()) cluster.set_qos(qos);
      if (!time_limit.empty()) cluster.set_time_limit(time_limit);
      if (*submit || *run) {
        sph::cli::SubmitOptions so;
        so.cluster = cluster;
        so.priority = priority;
        so.device = sph::cli::parse_device(device);
        so.label = label;
        so.watch = watch || *run;
        so.fetch_dir = *run ? out_dir : fetch_dir;
        return sph::cli::remote_submit(remote, load_with_overrides(case_path, sets), so, wopt);
      }
      if (*sweep) {
        case_path = sweep_file;
        sph::v1::SubmitSweepRequest req;
        if (!varies.empty()) {
          *req.mutable_base() = load_with_overrides(sweep_file, sets);
          sph::cli::add_vary_axes(req, varies);
        } else {
          req = sph::cli::load_sweep_file(sweep_file);
        }
        if (!study_error.empty()) req.set_study_error(study_error);
        if (*sweep->get_option("--priority")) req.set_priority(priority);
        if (*sweep->get_option("--device")) req.set_device(sph::cli::parse_device(device));
        if (!label.empty()) req.set_label(label);
        // Flags over the sweep file's `cluster:`, field by field (a merge takes only the fields set).
        if (cluster.ByteSizeLong() > 0) req.mutable_cluster()->MergeFrom(cluster);
        return sph::cli::remote_sweep(remote, req, watch);
      }
      if (*watch_cmd) return sph::cli::remote_watch(remote, job_id, wopt);
      if (*list) return sph::cli::remote_list(remote, states, sweep_id, limit);
      if (*show) return sph::cli::remote_show(remote, job_id);
      if (*cancel) return sph::cli::remote_cancel(remote, job_id);
      if (*regime_map)
        return sph::cli::remote_regime_map(
            remote, {sweep_id, map_x, map_y, map_x_label, map_y_label, out_dir.empty() ? sweep_id : out_dir, linear, map_reference});
      if (*fetch) return sph::cli::remote_fetch(remote, job_id, out_dir.empty() ? job_id : out_dir, names);
#else
      std::fprintf(stderr, "sphctl: this build has no daemon client (configure with gRPC); use run --local\n");
      return 2;
#endif
    }
    if (!partition.empty() || !account.empty() || !qos.empty() || !time_limit.empty())
      throw sph::caselib::CaseError({{"--partition", "", "--partition, --account, --qos and --time-limit ask a daemon's "
                                                      "Slurm cluster; run --local runs here (drop them, or drop --local)"}});
    // sphd's rules, without a daemon's limits on size: this machine's own run.
    sph::v1::CaseSpec spec;
    const sph::SimulationConfig cfg = admitted(case_path, sets, sph::caselib::unlimited(), &spec);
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
    opt.device = device_choice;
    opt.case_json = sph::caselib::to_json(spec);
    const sph::RunSummary s = sph::run_case(cfg, opt, &display);
    display.finish();
    if (json) {
      std::cout << sph::summary_json(s) << "\n";
    } else {
      std::printf("status: %s\n", sph::run_status_name(s.status));
      if (s.resumed_from) std::printf("resumed from: t = %.6g s\n", *s.resumed_from);
      if (s.failure) std::printf("stopped by: %s (%s)\n", s.failure->limit.c_str(), s.failure->message.c_str());
      std::printf("device: %s\n", s.device.c_str());
      std::printf("particles: %zu (fluid %zu)  steps: %ld  t_end: %.6g s  wall: %.2f s  particle-steps/s: %.4g\n",
                  s.particles, s.fluid_particles, s.steps, s.t_end, s.wall_s, s.particle_steps_per_s);
      std::printf("max |rho/rho0 - 1|: %.3e  governing dt limit: %s\n", s.max_density_error,
                  s.governing_dt_limit.c_str());
      for (const auto& [k, v] : s.errors) std::printf("error %s: %.6g\n", k.c_str(), v);
      if (!s.regime.empty()) std::printf("regime: %s (%s)\n", s.regime.c_str(), s.regime_reason.c_str());
      const auto abs_out = std::filesystem::absolute(out_dir).lexically_normal().string();
      std::printf("summary: %s/summary.json\n", abs_out.c_str());
      std::printf("ParaView: open %s/frames.xdmf\n", abs_out.c_str());
    }
    return s.status == sph::RunStatus::kCompleted ? 0 : 1;
  } catch (const sph::caselib::CaseError& e) {
    print_case_errors(e, case_path, json);
    return 2;
  } catch (const sph::caselib::CaseTooLarge& e) {
    if (json) std::cout << nlohmann::json{{"status", "too_large"}, {"file", case_path}, {"reason", e.what()}}.dump(2) << "\n";
    else std::fprintf(stderr, "%s: the case is too large for sphd's default limits: %s\n", case_path.c_str(), e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    // The scene itself does not fit (e.g. a periodic axis too short for the support).
    print_case_errors(sph::caselib::CaseError({{"", "", e.what()}}), case_path, json);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphctl: %s\n", e.what());
    return 3;
  }
}
