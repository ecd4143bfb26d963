#include "sph/server/job_runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "sph/driver/run.hpp"
#include "sph/io/summary_json.hpp"
#include "sph/caselib/case_file.hpp"

namespace sph::server {
namespace {

// The engine's callbacks → the job's events and log.
class EventObserver : public RunObserver {
 public:
  EventObserver(JobEventSink& events, const std::shared_ptr<spdlog::logger>& log,
                const std::function<void(double)>& on_progress)
      : events_(events), log_(log), on_progress_(on_progress) {}

  void on_progress(const Progress& p) override {
    v1::JobEvent e;
    auto* pr = e.mutable_progress();
    pr->set_step(p.step);
    pr->set_time(p.time);
    pr->set_end_time(p.end_time);
    pr->set_dt(p.dt);
    pr->set_dt_limit(p.dt_limit);
    pr->set_wall_s(p.wall_s);
    pr->set_eta_s(p.eta_s);
    pr->set_particle_steps_per_s(p.particle_steps_per_s);
    pr->set_max_density_error(p.max_density_error);
    pr->set_kinetic_energy(p.kinetic_energy);
    pr->set_particles(p.particles);
    events_.append(std::move(e));
    if (on_progress_ && p.end_time > 0) on_progress_(std::min(1.0, p.time / p.end_time));
  }
  void on_frame(const Frame& f) override { events_.publish_frame(f); }
  void on_log(const std::string& line) override { info(line); }

  void info(const std::string& line) { emit(spdlog::level::info, line); }
  void warn(const std::string& line) { emit(spdlog::level::warn, line); }
  void error(const std::string& line) { emit(spdlog::level::err, line); }

 private:
  // The job's event (its level as the API names it) and the daemon's log line.
  void emit(spdlog::level::level_enum level, const std::string& line) {
    events_.append(log_event(level == spdlog::level::err ? "error" : level == spdlog::level::warn ? "warn" : "info", line));
    log_->log(level, line);
  }
  JobEventSink& events_;
  std::shared_ptr<spdlog::logger> log_;
  std::function<void(double)> on_progress_;
};

v1::JobResult to_result(const RunSummary& s) {
  v1::JobResult r;
  r.set_status(run_status_name(s.status));
  r.set_device(s.device);
  r.set_particles(std::int64_t(s.particles));
  r.set_steps(s.steps);
  r.set_t_end(s.t_end);
  r.set_wall_s(s.wall_s);
  r.set_particle_steps_per_s(s.particle_steps_per_s);
  r.set_max_density_error(s.max_density_error);
  r.set_governing_dt_limit(s.governing_dt_limit);
  for (const auto& [k, v] : s.errors) (*r.mutable_errors())[k] = v;
  if (s.failure) {
    auto* f = r.mutable_failure();
    f->set_limit(s.failure->limit);
    f->set_message(s.failure->message);
    f->set_particle(s.failure->particle);
    f->set_time(s.failure_time.value_or(0));
    f->set_step(s.failure_step.value_or(0));
  }
  r.set_summary_json(summary_json(s));
  r.set_regime(s.regime);
  r.set_regime_reason(s.regime_reason);
  return r;
}

}  // namespace

v1::JobResult failure_result(const std::string& limit, const std::string& message) {
  v1::JobResult r;
  r.set_status("failed");
  r.mutable_failure()->set_limit(limit);
  r.mutable_failure()->set_message(message);
  r.mutable_failure()->set_particle(-1);
  return r;
}

JobOutcome engine_failure(const std::string& what) {
  JobOutcome out;
  out.end = JobEnd::kFailed;
  out.result = failure_result("engine_error", what);
  return out;
}

namespace {

// The result files and their folder to the disk, before the store records the job as ended: a
// power cut after that commit must not leave a COMPLETED job with empty or torn files.
void sync_results(const std::filesystem::path& job_dir, const std::vector<std::string>& files) {
  for (const auto& f : files) {
    const int fd = ::open((job_dir / f).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;
    (void)::fsync(fd);
    ::close(fd);
  }
  const int dir = ::open(job_dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

std::vector<std::string> result_files(const std::filesystem::path& job_dir) {
  std::vector<std::string> out;
  std::error_code ec;
  // Regular files of a real folder only: a link (to the folder or a file) may lead anywhere.
  if (!std::filesystem::is_directory(std::filesystem::symlink_status(job_dir, ec))) return out;
  for (const char* f : {"frames.h5", "frames.xdmf", "summary.json", "job.log"})
    if (std::filesystem::is_regular_file(std::filesystem::symlink_status(job_dir / f, ec))) out.emplace_back(f);
  return out;
}

JobOutcome run_job(const StoredJob& job, const JobPlacement& where, const RunnerSettings& settings,
                   JobEventSink& events, JobControl& control, const std::shared_ptr<spdlog::logger>& log,
                   const std::function<void(double)>& on_progress) {
  EventObserver obs(events, log, on_progress);
  JobOutcome out;
  try {
    const SimulationConfig cfg = caselib::to_config(job.spec);
    RunOptions opt;
    opt.out_dir = settings.job_dir.string();
    opt.device = where.device;
    opt.cuda_device = where.cuda_device;
    opt.threads = where.threads;
    opt.progress_interval_s = settings.progress_interval_s;
    opt.checkpoint_interval_s = settings.checkpoint_interval_s;
    opt.resume = true;  // a job that ran before (daemon stopped or killed) goes on from its checkpoint
    opt.cancel = &control.stop;
    opt.max_wall_s = settings.max_run_time_s;
    opt.case_json = caselib::to_json(job.spec);
    std::ostringstream where_text;
    where_text << "running on " << (where.device == DeviceChoice::kCuda ? "GPU " + std::to_string(where.cuda_device) : "the CPU")
               << " with " << where.threads << " thread" << (where.threads == 1 ? "" : "s");
    obs.info(where_text.str());
    const RunSummary s = run_case(cfg, opt, &obs);
    out.result = to_result(s);
    if (s.status == sph::RunStatus::kCompleted) {
      out.end = JobEnd::kCompleted;
      obs.info("completed: " + std::to_string(s.steps) + " steps, t = " + std::to_string(s.t_end) + " s, wall " +
               std::to_string(s.wall_s) + " s");
    } else if (s.status == sph::RunStatus::kCancelled) {
      out.end = control.shutdown.load() ? JobEnd::kInterrupted : JobEnd::kCancelled;
      obs.info(out.end == JobEnd::kInterrupted ? "interrupted by the daemon's shutdown at t = " + std::to_string(s.t_end) +
                                                     " s; it goes on from its checkpoint when the daemon restarts"
                                               : "cancelled at t = " + std::to_string(s.t_end) + " s");
    } else {
      out.end = JobEnd::kFailed;
      obs.warn("stopped by the stability guard: " +
               (s.failure ? s.failure->limit + ": " + s.failure->message
                          : std::string(sph::run_status_name(s.status))));
    }
  } catch (const std::exception& e) {
    // The case passed admission, so this is the machine's side: memory, the GPU, the disk.
    out = engine_failure(e.what());
    obs.error(std::string("the engine failed: ") + e.what());
  }
  out.files = result_files(settings.job_dir);
  sync_results(settings.job_dir, out.files);
  return out;
}

}  // namespace sph::server
