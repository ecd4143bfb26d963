#pragma once
// Where accepted jobs go to run. The local backend (scheduler.hpp) runs them on this machine's
// GPUs and cores; the Slurm backend (slurm_backend.hpp) hands each to a cluster's scheduler and
// follows it there. Both take the jobs the store holds as QUEUED and record every end in it.
#include <mutex>
#include <optional>
#include <string>

namespace sph::server {

class JobBackend {
 public:
  virtual ~JobBackend() = default;
  // Takes up what a previous daemon left running, then starts placing jobs.
  virtual void start() = 0;
  // Something was queued.
  virtual void wake() = 0;
  enum class CancelResult { kCancelled, kStopping, kAlreadyEnded, kNotFound };
  // A queued job ends now; a running one is asked to stop (it ends CANCELLED soon after).
  virtual CancelResult cancel(const std::string& id) = 0;
  // Progress of a running job, t / end_time, fresher than the stored record.
  virtual std::optional<double> live_progress(const std::string& id) = 0;
  // Stops placing jobs. Local runs checkpoint and stay queued for the next start; cluster jobs
  // go on, and the next start follows them again.
  virtual void shutdown() = 0;
};

class JobStore;
class JobEventHub;

// Ends a job the store holds as QUEUED and no runner has taken: CANCELLED, recorded, then its
// final event (after `lock`, which keeps the backend from taking it meanwhile, is released).
// kNotFound or kAlreadyEnded (lock kept) when it is not such a job.
JobBackend::CancelResult cancel_queued(JobStore& store, JobEventHub& hub, const std::string& id,
                                       std::unique_lock<std::mutex>& lock);

}  // namespace sph::server
