#pragma once
// The device manager and queue runner: one job per GPU, CPU jobs sharing a thread budget, the
// queue taken by priority (high first) and, within one priority, first come first served. A
// job's device request decides where it may go:
//   DEVICE_CUDA  a GPU (refused at submission by a daemon without one);
//   DEVICE_CPU   a CPU slot;
//   DEVICE_AUTO  a GPU when the daemon has any (it waits for one), else a CPU slot (and
//                DEVICE_UNSPECIFIED, a request that names no device, the same).
// Jobs that cannot be placed now do not hold back jobs for a free resource of another kind.
#include <spdlog/logger.h>

#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sph/server/job_backend.hpp"
#include "sph/server/job_events.hpp"
#include "sph/server/job_runner.hpp"
#include "sph/server/job_store.hpp"

namespace sph::server {

struct SchedulerSettings {
  std::filesystem::path jobs_dir;  // one folder per job id
  int gpus = 0;
  int cpu_threads = 1;
  int cpu_threads_per_job = 1;
  double checkpoint_interval_s = 60;
  double progress_interval_s = 0.5;
  double max_run_time_s = 0;  // wall seconds a job may run; 0: no limit
};

class Scheduler : public JobBackend {
 public:
  Scheduler(JobStore& store, JobEventHub& hub, SchedulerSettings settings, std::shared_ptr<spdlog::logger> log,
            std::vector<spdlog::sink_ptr> job_log_sinks);
  ~Scheduler() override;
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  // Puts jobs a previous daemon left RUNNING back in the queue (they resume from their
  // checkpoints), then starts placing jobs.
  void start() override;
  // Something was queued.
  void wake() override;
  // A queued job ends now; a running one is asked to stop (it ends CANCELLED within a step).
  CancelResult cancel(const std::string& id) override;
  // Progress of a running job, t / end_time, fresher than the stored record.
  std::optional<double> live_progress(const std::string& id) override;
  // Stops placing jobs, interrupts the running ones (each writes its checkpoint and stays
  // queued for the next start) and waits for them.
  void shutdown() override;

  int cpu_slots() const { return std::max(1, settings_.cpu_threads / settings_.cpu_threads_per_job); }

 private:
  struct Running {
    std::shared_ptr<JobControl> control;
    std::thread thread;
    int gpu = -1;  // -1: a CPU slot
    double progress = 0;
    bool done = false;
  };
  void dispatch_loop();
  void place_jobs();  // mu_ held
  void run_one(StoredJob job, JobPlacement where, std::shared_ptr<JobControl> control);
  std::shared_ptr<spdlog::logger> job_logger(const std::string& id, const std::filesystem::path& dir);

  JobStore& store_;
  JobEventHub& hub_;
  SchedulerSettings settings_;
  std::shared_ptr<spdlog::logger> log_;
  std::vector<spdlog::sink_ptr> job_log_sinks_;

  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false;
  bool woken_ = false;
  std::map<std::string, Running> running_;
  std::vector<bool> gpu_busy_;
  int cpu_busy_ = 0;
  std::thread dispatcher_;
};

}  // namespace sph::server
