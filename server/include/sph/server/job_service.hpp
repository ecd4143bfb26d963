#pragma once
// The simulation service itself, without a transport: admission, the queue, sweeps and
// studies, watching, cancelling and fetching, each call taking the API's own request message
// (sph.v1) and the caller its token named, and answering the response message or a Refusal.
// The gRPC server (simulation_service.hpp) and any other front end translate to it and
// from it; none holds a rule of its own.
#include <spdlog/logger.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sph/server/access.hpp"
#include "sph/caselib/admission.hpp"
#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"
#include "sph/server/refusal.hpp"
#include "sph/server/job_backend.hpp"
#include "sph/v1/service.pb.h"

namespace sph::server {

struct ServiceSettings {
  std::filesystem::path jobs_dir;
  AccessTable access;  // no tokens: every caller an anonymous admin
  int gpus = 0;
  int max_queued = 1000;
  caselib::AdmissionLimits limits;
  bool cluster = false;  // jobs go to a cluster (the Slurm backend): a request may carry a ClusterRequest
};

class JobService {
 public:
  JobService(JobStore& store, JobEventHub& hub, JobBackend& backend, ServiceSettings settings,
             std::shared_ptr<spdlog::logger> log);

  // The caller an `authorization` value names ("Bearer TOKEN"; nullptr: none sent), or why it
  // is refused (no or a wrong token, the daemon shutting down).
  Refused authenticate(const std::string* authorization, Caller& who) const;
  // Whether calls need a bearer token (the daemon has a token file or SPHD_TOKEN).
  bool token_required() const { return !settings_.access.open(); }
  // From now on every call is refused (kUnavailable) and open watches end.
  void begin_shutdown();

  // A ClusterRequest's fields, or why not (a daemon without a cluster, a value sbatch would misread).
  Refused check_cluster(const v1::ClusterRequest& c) const;
  Refused submit_case(const Caller& who, const v1::SubmitCaseRequest* req, v1::SubmitCaseResponse* out);
  Refused submit_sweep(const Caller& who, const v1::SubmitSweepRequest* req, v1::SubmitSweepResponse* out);
  Refused get_job(const Caller& who, const v1::GetJobRequest* req, v1::GetJobResponse* out);
  Refused list_jobs(const Caller& who, const v1::ListJobsRequest* req, v1::ListJobsResponse* out);
  Refused get_sweep(const Caller& who, const v1::GetSweepRequest* req, v1::GetSweepResponse* out);
  Refused cancel_job(const Caller& who, const v1::CancelJobRequest* req, v1::CancelJobResponse* out);
  // Writes the job's events to `write` (false: the watcher went away) until the final one;
  // `gone` is asked between batches whether the watcher left. Blocks its thread meanwhile.
  using EventSink = std::function<bool(const v1::JobEvent&)>;
  Refused watch_job(const Caller& who, const v1::WatchJobRequest* req, const EventSink& write,
                    const std::function<bool()>& gone);
  // Not calls of the gRPC service (whose watchers take frames in WatchJob's stream), but of a
  // client that polls for them (the HTTP gateway): the running job's newest frame once its
  // sequence is > `after_sequence`, waiting up to `wait`. out: nullptr when none came, or the
  // job is not running (`state` says which: queued, none yet; ended, its frames are stored).
  Refused live_frame(const Caller& who, const std::string& id, std::int64_t after_sequence, std::chrono::milliseconds wait,
                     std::shared_ptr<const HeldFrame>& out, v1::JobState& state);
  // An ended job's stored frames: the time of each; then one of them.
  Refused stored_frames(const Caller& who, const std::string& id, std::vector<double>& times);
  Refused stored_frame(const Caller& who, const std::string& id, std::int64_t index, Frame& out);
  using ChunkSink = std::function<bool(const v1::FetchFileResponse&)>;
  Refused fetch_file(const Caller& who, const v1::FetchFileRequest* req, const ChunkSink& write,
                     const std::function<bool()>& gone);

 private:
  Refused check_device(v1::Device d) const;
  std::string new_id(char prefix);
  Refused sweep_of(const std::string& id, const Caller& who, v1::Sweep* out);
  std::optional<v1::Job> job_with_live_progress(const std::string& id);
  // The frames.h5 of an ended job `who` may see, or why there is none to read.
  Refused frames_file(const Caller& who, const std::string& id, std::string& h5_path);
  // A running job's progress and newest progress event, from its runner.
  void add_live_progress(v1::Job& j);
  // The stored job when `who` may see it (another user's job is NOT_FOUND, as an unknown one).
  std::optional<StoredJob> visible_job(const std::string& id, const Caller& who);
  static Refusal not_found_job(const std::string& id);

  JobStore& store_;
  JobEventHub& hub_;
  JobBackend& backend_;
  ServiceSettings settings_;
  std::shared_ptr<spdlog::logger> log_;
  std::atomic<bool> shutting_down_{false};
  std::mutex submit_mu_;  // one submission at a time: the queue limit and ids stay exact
};

// Particles [first, first + count) of every `stride`-th particle of `f`, as one chunk.
v1::FrameChunk frame_chunk(const Frame& f, std::size_t stride, std::size_t first, std::size_t count,
                           std::size_t total);

}  // namespace sph::server
