// sphd: the simulation daemon. Serves sph.v1.SimulationService, grpc.health.v1 and server reflection
// on one address (127.0.0.1:50051 unless told otherwise), keeps its queue in DATA_DIR/jobs.db
// and each job's files in DATA_DIR/jobs/ID/. SIGTERM, SIGINT or SIGHUP: running jobs write their
// checkpoints and stay queued, then it exits 0. docs/operations.md describes every setting.
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/grpcpp.h>
#include <pthread.h>
#include <unistd.h>
#include <sys/stat.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sph/engine/solver.hpp"
#include "sph/version.hpp"
#include "sph/server/daemon_config.hpp"
#include "sph/server/http_gateway.hpp"
#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"
#include "sph/server/listen_address.hpp"
#include "sph/server/scheduler.hpp"
#include "sph/server/simulation_service.hpp"
#include "sph/server/slurm_backend.hpp"
#include "sph/server/worker.hpp"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The dashboard's files: `setting` if given ("none": no dashboard), else the installed ones
// (PREFIX/share/sph/web beside PREFIX/bin/sphd), else those this build tree made; "" when none.
std::string dashboard_root(const std::string& setting, const std::shared_ptr<spdlog::logger>& log) {
  if (setting == "none") return "";
  if (!setting.empty()) {
    if (!std::filesystem::is_regular_file(std::filesystem::path(setting) / "index.html"))
      throw std::runtime_error("web_root: '" + setting + "' holds no index.html (the dashboard's built files)");
    return setting;
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::filesystem::path> candidates;
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "sph" / "web");
#ifdef SPH_WEB_BUILD_DIR
  candidates.emplace_back(SPH_WEB_BUILD_DIR);
#endif
  for (const auto& c : candidates)
    if (std::filesystem::is_regular_file(c / "index.html")) return c.string();
  log->warn("no dashboard: its files were not built (npm ci in web/, then build), so / answers 404; the API is served");
  return "";
}

// A folder the daemon (and, with the Slurm backend, the nodes) must write: refused at start
// when it cannot, not found out when the first job ends.
void check_writable(const std::filesystem::path& dir) {
  const auto probe = dir / (".write-test-" + std::to_string(::getpid()));
  std::ofstream f(probe);
  f << "x";
  f.close();
  const bool ok = bool(f);
  std::error_code ec;
  std::filesystem::remove(probe, ec);
  if (!ok) throw std::runtime_error("data_dir: '" + dir.string() + "' is not writable by this user");
}

std::string own_path() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

}  // namespace

int main(int argc, char** argv) {
  // OpenMP's threads spin at every barrier by default: on cores another job or process shares,
  // a spinning run crawls (two on two cores slow each other about 20x). The runtime reads the
  // policy once, as it loads, so the daemon restarts itself with it set unless the operator
  // chose one.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: go on with the runtime's default
  }
  using sph::server::DaemonConfig;
  DaemonConfig cfg;
  std::string config_file;
  // The settings file comes first and the flags override it: find --config before the full parse,
  // load the file into `cfg`, then parse every flag into `cfg` itself.
  {
    CLI::App pre;
    pre.set_help_flag();
    pre.allow_extras();
    pre.add_option("--config,-c", config_file);
    try {
      pre.parse(argc, argv);
    } catch (const CLI::ParseError&) {
      // The full parse below reports what is wrong with the command line.
    }
  }
  try {
    if (!config_file.empty()) sph::server::load_config_file(config_file, cfg);
    sph::server::load_environment(cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphd: %s\n", e.what());
    return 2;
  }
  CLI::App app{"sphd: the SPH simulation daemon"};
  app.set_version_flag("--version", std::string("sphd ") + sph::kVersion + " (commit " + sph::kCommit + ")");
  app.add_option("--config,-c", config_file, "YAML settings file (docs/operations.md)");
  app.add_option("--listen", cfg.listen, "host:port to serve on (port 0: any free port)");
  app.add_option("--data-dir", cfg.data_dir, "Job database and result folders");
  app.add_option("--port-file", cfg.port_file, "Write the bound port here once serving");
  app.add_option("--http-listen", cfg.http_listen, "host:port of the JSON API and event streams (\"\": none)");
  app.add_option("--http-port-file", cfg.http_port_file, "Write the bound HTTP port here once serving");
  app.add_option("--web-root", cfg.web_root, "The dashboard's built files (default: the installed or built ones; none: no dashboard)");
  app.add_option("--token-file", cfg.token_file, "Clients and their bearer tokens: TOKEN USER [ROLE] a line (mode 600)");
  app.add_flag("--insecure", cfg.insecure, "Allow a non-loopback --listen without tokens");
  app.add_option("--max-run-time", cfg.max_run_time_s, "Wall seconds a job may run before it fails (0: no limit)");
  app.add_option("--tls-cert", cfg.tls_cert, "PEM certificate chain (TLS)");
  app.add_option("--tls-key", cfg.tls_key, "PEM private key (TLS)");
  app.add_option("--gpus", cfg.gpus, "GPUs to schedule on (-1: all visible, 0: none)");
  app.add_option("--cpu-threads", cfg.cpu_threads, "CPU threads all CPU jobs share (0: every core)");
  app.add_option("--cpu-threads-per-job", cfg.cpu_threads_per_job, "Threads of one CPU job (0: all)");
  app.add_option("--checkpoint-interval", cfg.checkpoint_interval_s, "Wall seconds between checkpoints");
  app.add_option("--progress-interval", cfg.progress_interval_s, "Wall seconds between progress events");
  app.add_option("--max-queued", cfg.max_queued, "Queued + running jobs beyond which submits are refused");
  app.add_option("--max-particles", cfg.max_particles, "Largest case accepted (0: from memory)");
  app.add_option("--log-level", cfg.log_level, "trace, debug, info, warn, error");
  app.add_option_function<std::string>(
      "--backend",
      [&cfg](const std::string& name) {
        try {
          cfg.backend = sph::server::parse_backend(name);
        } catch (const std::runtime_error& e) {
          throw CLI::ValidationError("--backend", e.what());
        }
      },
      "Where jobs run: local (this machine) or slurm (docs/operations.md)");
  app.add_option("--slurm-partition", cfg.slurm_partition, "Slurm partition of every job (\"\": the cluster's default)");
  app.add_option("--slurm-time-limit", cfg.slurm_time_limit, "sbatch --time of every job, e.g. 2:00:00");
  app.add_option("--slurm-gpu-gres", cfg.slurm_gpu_gres, "What a GPU job asks Slurm for (\"\": the cluster has no GPUs)");
  std::string worker_dir;
  app.add_option("--worker", worker_dir,
                 "Run the one job of JOB_DIR/task.pb and exit (what the Slurm backend starts on a node)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (!worker_dir.empty()) return sph::server::run_worker(worker_dir);

  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] [%n] %v");
  auto log = std::make_shared<spdlog::logger>("sphd", console);
  try {
    sph::server::finalize_config(cfg);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphd: %s\n", e.what());
    return 2;
  }
  ::unsetenv("SPHD_TOKEN");  // read; the commands sphd runs (sbatch exports its environment) need not see it
  log->set_level(spdlog::level::from_str(cfg.log_level));
  log->flush_on(spdlog::level::info);

  // Signals go to this thread alone (sigwait below); every thread started later inherits the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGHUP);  // a closed terminal or a reload request: stop as for SIGTERM
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  try {
    // The queue, the cases and the results are the daemon's user's alone: folders 0700, files 0600.
    umask(077);
    const std::filesystem::path data = cfg.data_dir, jobs = data / "jobs";
    std::filesystem::create_directories(jobs);
    std::filesystem::permissions(data, std::filesystem::perms::owner_all, std::filesystem::perm_options::replace);
    std::filesystem::permissions(jobs, std::filesystem::perms::owner_all, std::filesystem::perm_options::replace);
    check_writable(jobs);
    const bool on_slurm = cfg.backend == sph::server::Backend::kSlurm;
    const int visible = on_slurm ? 0 : sph::cuda_device_count();
    const int gpus = cfg.gpus < 0 ? visible : std::min(cfg.gpus, visible);
    if (cfg.gpus > visible) log->warn("--gpus {} asked, but only {} GPU(s) are visible: using {}", cfg.gpus, visible, gpus);
    for (int g = 0; g < gpus; ++g) log->info("GPU {}: {}", g, sph::cuda_device_name(g));
    sph::server::JobStore store(data / "jobs.db");
    sph::server::JobEventHub hub(jobs);
    sph::server::SchedulerSettings ss{jobs, gpus, cfg.cpu_threads, cfg.cpu_threads_per_job, cfg.checkpoint_interval_s,
                                      cfg.progress_interval_s, cfg.max_run_time_s};
    std::unique_ptr<sph::server::JobBackend> backend;
    if (on_slurm) {
      sph::server::SlurmSettings sl;
      sl.jobs_dir = std::filesystem::absolute(jobs);
      sl.worker_command = cfg.slurm_worker_command.empty() ? own_path() : cfg.slurm_worker_command;
      sl.partition = cfg.slurm_partition;
      sl.account = cfg.slurm_account;
      sl.qos = cfg.slurm_qos;
      sl.time_limit = cfg.slurm_time_limit;
      sl.gpu_gres = cfg.slurm_gpu_gres;
      sl.cpus_per_job = cfg.slurm_cpus_per_job;
      sl.sbatch_options = cfg.slurm_sbatch_options;
      sl.poll_interval_s = cfg.slurm_poll_interval_s;
      sl.max_requeues = cfg.slurm_max_requeues;
      sl.checkpoint_interval_s = cfg.checkpoint_interval_s;
      sl.progress_interval_s = cfg.progress_interval_s;
      sl.max_run_time_s = cfg.max_run_time_s;
      sph::server::check_slurm(sl);
      log->info("backend slurm: jobs go to sbatch{}{}, worker {}", cfg.slurm_partition.empty() ? "" : " -p " + cfg.slurm_partition,
                cfg.slurm_gpu_gres.empty() ? " (no GPUs)" : " (GPU jobs with --gres=" + cfg.slurm_gpu_gres + ")", sl.worker_command);
      backend = std::make_unique<sph::server::SlurmBackend>(store, hub, sl, log);
    } else {
      backend = std::make_unique<sph::server::Scheduler>(store, hub, ss, log, std::vector<spdlog::sink_ptr>{console});
    }
    // With Slurm, the cluster has GPUs when GPU jobs may ask for one.
    const int service_gpus = on_slurm ? (cfg.slurm_gpu_gres.empty() ? 0 : 1) : gpus;
    sph::server::JobService jobs_service(store, hub, *backend,
                                         {jobs, cfg.access, service_gpus, cfg.max_queued, {cfg.max_particles}, on_slurm}, log);
    sph::server::SimulationService service(jobs_service);
    std::unique_ptr<sph::server::HttpGateway> http;
    int http_port = 0;
    if (!cfg.http_listen.empty()) {
      const std::string web = dashboard_root(cfg.web_root, log);
      http = std::make_unique<sph::server::HttpGateway>(jobs_service, log, web, cfg.tls_cert, cfg.tls_key);
      http_port = http->bind(cfg.http_listen);
    }

    grpc::EnableDefaultHealthCheckService(true);
    grpc::reflection::InitProtoReflectionServerBuilderPlugin();
    std::shared_ptr<grpc::ServerCredentials> creds;
    if (!cfg.tls_cert.empty()) {
      grpc::SslServerCredentialsOptions tls;
      const std::string key = read_file(cfg.tls_key), cert = read_file(cfg.tls_cert);
      if (key.find("-----BEGIN") == std::string::npos || key.find("PRIVATE KEY-----") == std::string::npos)
        throw std::runtime_error("tls_key: '" + cfg.tls_key + "' is not a PEM private key");
      if (cert.find("-----BEGIN CERTIFICATE-----") == std::string::npos)
        throw std::runtime_error("tls_cert: '" + cfg.tls_cert + "' is not a PEM certificate");
      tls.pem_key_cert_pairs.push_back({key, cert});
      creds = grpc::SslServerCredentials(tls);
    } else {
      creds = grpc::InsecureServerCredentials();
      if (!sph::server::is_loopback(cfg.listen))
        log->warn("serving {} without TLS: tokens and cases cross the network in clear (set tls_cert and tls_key)",
                  cfg.listen);
    }
    if (!sph::server::is_loopback(cfg.listen) && cfg.access.open())
      log->warn("serving {} without a token (insecure: true): anyone who reaches it can submit and cancel jobs",
                cfg.listen);
    int port = 0;
    grpc::ServerBuilder builder;
    builder.AddListeningPort(cfg.listen, creds, &port);
    // gRPC sets SO_REUSEPORT by default: a second daemon on the same port would start and take
    // half of the connections (and of the clients' tokens and cases). Refuse instead.
    builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
    builder.RegisterService(&service);
    builder.SetMaxSendMessageSize(8 << 20);
    std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
    if (!server || port == 0) {
      const std::string why = sph::server::why_cannot_listen(cfg.listen);
      throw std::runtime_error("listen: cannot serve gRPC on " + cfg.listen + ": " +
                               (!why.empty()              ? why
                                : cfg.tls_cert.empty()    ? std::string("not an address gRPC accepts")
                                                          : std::string("tls_cert and tls_key are not a matching "
                                                                        "certificate and key, or not an address")));
    }
    backend->start();
    if (http) {
      http->start();
      log->info("HTTP API on {} (port {}): /api/v1/", cfg.http_listen, http_port);
    }
    // Health by the service's name too, as load balancers and Kubernetes probes ask for it.
    server->GetHealthCheckService()->SetServingStatus(true);
    server->GetHealthCheckService()->SetServingStatus(sph::v1::SimulationService::service_full_name(), true);
    log->info("serving on {} (port {}), data in {}, {} GPU(s), {} CPU thread(s) in slots of {}{}{}", cfg.listen, port,
              data.string(), gpus, cfg.cpu_threads, cfg.cpu_threads_per_job, cfg.access.open() ? "" : ", " + std::to_string(cfg.access.clients()) + " client token(s)",
              cfg.tls_cert.empty() ? "" : ", TLS");
    // Readers never see a half-written file: each is written aside and renamed; the HTTP port
    // first, so that a reader waiting for the gRPC port file finds both.
    auto write_port = [](const std::string& file, int p) {
      const std::string tmp = file + ".tmp";
      std::ofstream(tmp) << p << "\n";
      std::filesystem::rename(tmp, file);
    };
    if (!cfg.http_port_file.empty() && http) write_port(cfg.http_port_file, http_port);
    if (!cfg.port_file.empty()) write_port(cfg.port_file, port);

    int sig = 0;
    sigwait(&stop_signals, &sig);
    const char* signal_name = sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "SIGINT";
    if (on_slurm) log->info("{}: stopping; Slurm jobs go on, and the next start follows them again", signal_name);
    else log->info("{}: stopping; running jobs checkpoint and stay queued", signal_name);
    server->GetHealthCheckService()->SetServingStatus(false);
    server->GetHealthCheckService()->SetServingStatus(sph::v1::SimulationService::service_full_name(), false);
    jobs_service.begin_shutdown();
    if (http) http->stop();
    backend->shutdown();
    server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
    log->info("stopped");
    return 0;
  } catch (const std::exception& e) {
    log->error("{}", e.what());
    return 3;
  }
}
