#pragma once
// The Slurm backend: every accepted job becomes a Slurm job (sbatch), which runs
// `sphd --worker JOB_DIR` on a node (worker.hpp) in the job's folder on a filesystem the daemon
// and the nodes share. One thread follows all of them: it hands queued jobs to sbatch, asks
// squeue where each stands, relays what the workers write (events, frames; worker_files.hpp)
// to the jobs' event logs, and records each end in the store. The store keeps each job's Slurm
// id, so a daemon restarted (or killed) while Slurm jobs run follows them again.
//
// Ends: the worker's outcome.pb says completed or failed; a job cancelled here or in Slurm ends
// CANCELLED; NODE_FAIL, PREEMPTED and BOOT_FAIL send the job to Slurm again (it resumes from
// its checkpoint) up to max_requeues times; any other end without an outcome (TIMEOUT,
// OUT_OF_MEMORY, a worker that could not start) fails the job with Slurm's state, reason and
// the tail of its output. A pending job Slurm will never start (PartitionTimeLimit, an invalid
// account, ...) is cancelled in Slurm and failed with that reason.
#include <spdlog/logger.h>

#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <chrono>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "sph/server/job_backend.hpp"
#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"
#include "sph/server/slurm_cli.hpp"
#include "sph/server/worker_files.hpp"

namespace sph::server {

struct SlurmSettings {
  std::filesystem::path jobs_dir;     // shared with the nodes, at the same path
  std::string worker_command;         // sphd as the nodes run it (its own path by default)
  std::string partition, account, qos, time_limit;
  std::string gpu_gres = "gpu:1";     // asked for by a GPU job; "": the cluster has no GPUs
  int cpus_per_job = 1;               // cores (and OpenMP threads) of a CPU job
  std::vector<std::string> sbatch_options;  // further sbatch options, e.g. "--constraint=h100"
  double poll_interval_s = 1;
  int max_requeues = 2;
  double command_timeout_s = 30;      // an sbatch, squeue or scancel that takes longer failed
  double checkpoint_interval_s = 60;
  double progress_interval_s = 0.5;
  double max_run_time_s = 0;
};

// Throws std::runtime_error, naming the setting, when Slurm cannot be reached or does not have
// the partition the settings name.
void check_slurm(const SlurmSettings& s);

class SlurmBackend : public JobBackend {
 public:
  SlurmBackend(JobStore& store, JobEventHub& hub, SlurmSettings settings, std::shared_ptr<spdlog::logger> log);
  ~SlurmBackend() override;
  SlurmBackend(const SlurmBackend&) = delete;
  SlurmBackend& operator=(const SlurmBackend&) = delete;

  void start() override;
  void wake() override;
  CancelResult cancel(const std::string& id) override;
  std::optional<double> live_progress(const std::string& id) override;
  void shutdown() override;

 private:
  struct Tracked {
    v1::Job record;  // as stored; this thread is its only writer while the job is followed
    std::shared_ptr<JobEventLog> events;
    std::unique_ptr<WorkerEventReader> reader;
    double progress = 0;
    bool cancel_requested = false;
    std::chrono::steady_clock::time_point last_saved;
    std::optional<std::chrono::steady_clock::time_point> ended_since;  // Slurm's end seen, no outcome yet
  };
  Tracked track(const v1::Job& record);  // its event log and the worker's files, from the offset kept
  void follow_loop();
  void submit_queued();
  void submit(StoredJob job);
  void poll();
  // Relays what the worker wrote since the last call.
  void relay(Tracked& t);
  // Acts on where the job stands: `slurm` is squeue's line for it (nullptr: not listed), `known`
  // false when squeue did not answer (then only the worker's outcome counts). A job that ends
  // leaves tracked_, and `t` with it.
  void settle(Tracked& t, const SlurmJobState* slurm, bool known);
  void end_job(Tracked& t, v1::JobState state, const v1::JobResult& result, const std::vector<std::string>& files);
  void fail_queued(v1::Job record, const std::string& message);
  std::filesystem::path dir_of(const std::string& id) const { return settings_.jobs_dir / id; }
  std::string slurm_output_tail(const std::string& id, const std::string& slurm_id) const;

  JobStore& store_;
  JobEventHub& hub_;
  SlurmSettings settings_;
  std::shared_ptr<spdlog::logger> log_;

  // Held for in-memory state only, never across a command or a store write, except around a
  // queued job's submission (so a cancel and an sbatch of the same job do not cross).
  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false;
  bool woken_ = false;
  std::map<std::string, Tracked> tracked_;
  std::string submitting_;                 // the queued job sbatch is being asked for now
  bool cancel_while_submitting_ = false;   // and a cancel of it came meanwhile
  std::set<std::string> maybe_submitted_;  // queued at start with no Slurm id: squeue is asked by name first
  std::string squeue_error_;               // the last squeue failure, logged once
  std::string sbatch_error_;               // the last sbatch failure worth a retry, logged once
  std::thread follower_;
};

}  // namespace sph::server
