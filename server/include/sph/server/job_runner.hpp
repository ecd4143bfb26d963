#pragma once
// Runs one job on the engine (run_case) and turns what happens into its event stream, its log
// and its result. The engine checkpoints into the job's folder; a job that was interrupted
// (daemon stopped, or killed) goes on from its last checkpoint when it runs again.
#include <spdlog/logger.h>

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>
#include <memory>

#include "sph/engine/solver.hpp"
#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"

namespace sph::server {

// Where and how a job runs, as the scheduler placed it.
struct JobPlacement {
  DeviceChoice device = DeviceChoice::kCpu;
  int cuda_device = 0;
  int threads = 1;  // OpenMP threads of the run's CPU loops
};

struct RunnerSettings {
  std::filesystem::path job_dir;  // frames.h5, frames.xdmf, summary.json, checkpoint.h5, job.log
  double checkpoint_interval_s = 60;
  double progress_interval_s = 0.5;
  double max_run_time_s = 0;  // wall seconds; 0: no limit
};

// Why a run is being stopped early.
struct JobControl {
  std::atomic<bool> stop{false};
  std::atomic<bool> shutdown{false};  // set with stop: the daemon stops, the job stays queued
};

enum class JobEnd { kCompleted, kFailed, kCancelled, kInterrupted };

struct JobOutcome {
  JobEnd end = JobEnd::kFailed;
  v1::JobResult result;
  std::vector<std::string> files;  // what FetchFile serves
};

// Never throws: an engine exception becomes a failed job with its message.
JobOutcome run_job(const StoredJob& job, const JobPlacement& where, const RunnerSettings& settings,
                   JobEventSink& events, JobControl& control, const std::shared_ptr<spdlog::logger>& log,
                   const std::function<void(double progress)>& on_progress);

// A failed job's result: the limit that stopped it ("engine_error", "cluster", ...) and why.
v1::JobResult failure_result(const std::string& limit, const std::string& message);
// A job that failed on the machine's side (memory, the GPU, the disk): limit "engine_error".
JobOutcome engine_failure(const std::string& what);

// The result files a job's folder offers now, in a fixed order: those of the four names that are
// regular files (not links) in a folder that is not a link.
std::vector<std::string> result_files(const std::filesystem::path& job_dir);

}  // namespace sph::server
