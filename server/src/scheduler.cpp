#include "sph/server/scheduler.hpp"

#include "sph/server/wall_clock.hpp"

#include <spdlog/sinks/basic_file_sink.h>

#include <algorithm>
#include <chrono>

namespace sph::server {
Scheduler::Scheduler(JobStore& store, JobEventHub& hub, SchedulerSettings settings,
                     std::shared_ptr<spdlog::logger> log, std::vector<spdlog::sink_ptr> job_log_sinks)
    : store_(store),
      hub_(hub),
      settings_(std::move(settings)),
      log_(std::move(log)),
      job_log_sinks_(std::move(job_log_sinks)),
      gpu_busy_(std::size_t(std::max(0, settings_.gpus)), false) {}

Scheduler::~Scheduler() { shutdown(); }

void Scheduler::start() {
  for (v1::Job j : store_.running()) {
    // Its run was cut short (kill -9, power): it goes on from its last checkpoint.
    j.set_state(v1::JOB_STATE_QUEUED);
    store_.update(j);
    log_->info("job {} was running when the daemon stopped: queued again, it resumes from its checkpoint", j.id());
  }
  dispatcher_ = std::thread([this] { dispatch_loop(); });
}

void Scheduler::wake() {
  {
    std::lock_guard lock(mu_);
    woken_ = true;
  }
  cv_.notify_all();
}

void Scheduler::dispatch_loop() {
  std::unique_lock lock(mu_);
  while (!stopping_) {
    for (auto it = running_.begin(); it != running_.end();) {
      if (it->second.done) {
        it->second.thread.join();
        it = running_.erase(it);
      } else {
        ++it;
      }
    }
    try {
      place_jobs();
    } catch (const std::exception& e) {
      log_->error("placing jobs failed: {} (trying again)", e.what());
    }
    cv_.wait_for(lock, std::chrono::seconds(1), [&] { return woken_ || stopping_; });
    woken_ = false;
  }
}

void Scheduler::place_jobs() {
  const int slots = cpu_slots();
  // The scan reads ids and devices only; a job's case is read and parsed once, when it is placed.
  for (const QueuedJob& q : store_.queued()) {
    if (running_.count(q.id)) continue;
    const bool automatic = q.device == v1::DEVICE_AUTO || q.device == v1::DEVICE_UNSPECIFIED;
    const bool wants_gpu = q.device == v1::DEVICE_CUDA || (automatic && settings_.gpus > 0);
    if (wants_gpu ? std::find(gpu_busy_.begin(), gpu_busy_.end(), false) == gpu_busy_.end() : cpu_busy_ >= slots)
      continue;
    std::optional<StoredJob> stored = store_.get(q.id);
    if (!stored || stored->job.state() != v1::JOB_STATE_QUEUED) continue;
    StoredJob& j = *stored;
    JobPlacement where;
    int gpu = -1;
    if (wants_gpu) {
      gpu = int(std::find(gpu_busy_.begin(), gpu_busy_.end(), false) - gpu_busy_.begin());
      where.device = DeviceChoice::kCuda;
      where.cuda_device = gpu;
      where.threads = 1;  // the GPU does the work; the host thread writes frames
      gpu_busy_[std::size_t(gpu)] = true;
    } else {
      where.device = DeviceChoice::kCpu;
      where.threads = settings_.cpu_threads_per_job;
      ++cpu_busy_;
    }
    j.job.set_state(v1::JOB_STATE_RUNNING);
    j.job.set_device(gpu >= 0 ? "cuda:" + std::to_string(gpu) : "cpu");
    if (!j.job.has_start_time()) *j.job.mutable_start_time() = timestamp_now();
    store_.update(j.job);
    auto control = std::make_shared<JobControl>();
    Running& r = running_[j.job.id()];
    r.control = control;
    r.gpu = gpu;
    r.progress = j.job.progress();
    log_->info("job {} ({}) placed on {}", j.job.id(), j.job.name(), gpu >= 0 ? "GPU " + std::to_string(gpu) : "the CPU");
    r.thread = std::thread([this, job = std::move(j), where, control]() mutable { run_one(std::move(job), where, control); });
  }
}

std::shared_ptr<spdlog::logger> Scheduler::job_logger(const std::string& id, const std::filesystem::path& dir) {
  auto sinks = job_log_sinks_;
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "job.log").string());
  file->set_pattern("%Y-%m-%d %H:%M:%S.%e [%l] %v");
  sinks.push_back(file);
  auto l = std::make_shared<spdlog::logger>("job " + id, sinks.begin(), sinks.end());
  l->set_level(log_->level());
  l->flush_on(spdlog::level::info);
  return l;
}

void Scheduler::run_one(StoredJob job, JobPlacement where, std::shared_ptr<JobControl> control) {
  const std::filesystem::path dir = settings_.jobs_dir / job.job.id();
  v1::Job record = job.job;
  JobOutcome outcome;
  std::shared_ptr<JobEventLog> events;
  try {
    std::filesystem::create_directories(dir);
    events = hub_.open(record.id());
    auto log = job_logger(record.id(), dir);
    RunnerSettings rs{dir, settings_.checkpoint_interval_s, settings_.progress_interval_s, settings_.max_run_time_s};
    auto last_saved = std::chrono::steady_clock::now();
    auto on_progress = [&](double p) {
      {
        std::lock_guard lock(mu_);
        running_[record.id()].progress = p;
      }
      record.set_progress(p);
      // The stored record follows every few seconds, so GetJob after a restart is close too.
      if (std::chrono::steady_clock::now() - last_saved > std::chrono::seconds(5)) {
        store_.update(record);
        last_saved = std::chrono::steady_clock::now();
      }
    };
    outcome = run_job(job, where, rs, *events, *control, log, on_progress);
  } catch (const std::exception& e) {
    outcome = engine_failure(e.what());
    log_->error("job {}: {}", record.id(), e.what());
  }

  switch (outcome.end) {
    case JobEnd::kCompleted: record.set_state(v1::JOB_STATE_COMPLETED); break;
    case JobEnd::kFailed: record.set_state(v1::JOB_STATE_FAILED); break;
    case JobEnd::kCancelled: record.set_state(v1::JOB_STATE_CANCELLED); break;
    case JobEnd::kInterrupted: record.set_state(v1::JOB_STATE_QUEUED); break;
  }
  if (outcome.end != JobEnd::kInterrupted) {
    *record.mutable_end_time() = timestamp_now();
    *record.mutable_result() = outcome.result;
    if (outcome.end == JobEnd::kCompleted) record.set_progress(1);
  }
  record.clear_files();
  for (const auto& f : outcome.files) record.add_files(f);
  try {
    store_.update(record);  // before the final event: a watcher that sees it finds the job ended
    if (events && outcome.end != JobEnd::kInterrupted) events->append_finished_once(record);
  } catch (const std::exception& e) {
    log_->error("job {}: recording its end failed: {}", record.id(), e.what());
  }
  log_->info("job {} {}", record.id(), v1::JobState_Name(record.state()));
  {
    std::lock_guard lock(mu_);
    Running& r = running_[record.id()];
    if (r.gpu >= 0) gpu_busy_[std::size_t(r.gpu)] = false;
    else --cpu_busy_;
    r.done = true;
    woken_ = true;
  }
  cv_.notify_all();
}

Scheduler::CancelResult Scheduler::cancel(const std::string& id) {
  std::unique_lock lock(mu_);
  if (auto it = running_.find(id); it != running_.end()) {
    if (it->second.done) return CancelResult::kAlreadyEnded;
    it->second.control->stop = true;
    return CancelResult::kStopping;
  }
  const CancelResult r = cancel_queued(store_, hub_, id, lock);
  if (r == CancelResult::kCancelled) log_->info("job {} cancelled while queued", id);
  return r;
}

std::optional<double> Scheduler::live_progress(const std::string& id) {
  std::lock_guard lock(mu_);
  auto it = running_.find(id);
  if (it == running_.end()) return std::nullopt;
  return it->second.progress;
}

void Scheduler::shutdown() {
  {
    std::lock_guard lock(mu_);
    if (stopping_ && !dispatcher_.joinable()) return;
    stopping_ = true;
    for (auto& [id, r] : running_) {
      r.control->shutdown = true;
      r.control->stop = true;
    }
  }
  cv_.notify_all();
  if (dispatcher_.joinable()) dispatcher_.join();
  // The dispatcher no longer reaps: join the workers here (each checkpoints and records itself).
  std::vector<std::thread> workers;
  {
    std::lock_guard lock(mu_);
    for (auto& [id, r] : running_)
      if (r.thread.joinable()) workers.push_back(std::move(r.thread));
  }
  for (auto& t : workers) t.join();
  std::lock_guard lock(mu_);
  running_.clear();
}

}  // namespace sph::server
