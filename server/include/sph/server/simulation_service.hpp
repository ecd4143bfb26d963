#pragma once
// sph.v1.SimulationService (proto/sph/v1/service.proto) on the gRPC synchronous server: admission,
// the queue, watching and fetching. Each RPC runs on one of gRPC's threads; a watcher's
// stream blocks only its own thread.
#include <spdlog/logger.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "sph/server/access.hpp"
#include "sph/server/case_admission.hpp"
#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"
#include "sph/server/scheduler.hpp"
#include "sph/v1/service.grpc.pb.h"

namespace sph::server {

struct ServiceSettings {
  std::filesystem::path jobs_dir;
  AccessTable access;  // no tokens: every caller an anonymous admin
  int gpus = 0;
  int max_queued = 1000;
  AdmissionLimits limits;
};

class SimulationService final : public v1::SimulationService::Service {
 public:
  SimulationService(JobStore& store, JobEventHub& hub, Scheduler& scheduler, ServiceSettings settings,
                    std::shared_ptr<spdlog::logger> log);

  // From now on every call is refused with UNAVAILABLE and open streams end.
  void begin_shutdown();

  grpc::Status SubmitCase(grpc::ServerContext*, const v1::SubmitCaseRequest*, v1::SubmitCaseResponse*) override;
  grpc::Status SubmitSweep(grpc::ServerContext*, const v1::SubmitSweepRequest*, v1::SubmitSweepResponse*) override;
  grpc::Status GetJob(grpc::ServerContext*, const v1::GetJobRequest*, v1::GetJobResponse*) override;
  grpc::Status ListJobs(grpc::ServerContext*, const v1::ListJobsRequest*, v1::ListJobsResponse*) override;
  grpc::Status GetSweep(grpc::ServerContext*, const v1::GetSweepRequest*, v1::GetSweepResponse*) override;
  grpc::Status CancelJob(grpc::ServerContext*, const v1::CancelJobRequest*, v1::CancelJobResponse*) override;
  grpc::Status WatchJob(grpc::ServerContext*, const v1::WatchJobRequest*,
                        grpc::ServerWriter<v1::WatchJobResponse>*) override;
  grpc::Status FetchFile(grpc::ServerContext*, const v1::FetchFileRequest*,
                         grpc::ServerWriter<v1::FetchFileResponse>*) override;

 private:
  // The caller its token names, or why it is refused (no or a wrong token, shutting down).
  grpc::Status admit(grpc::ServerContext* ctx, Caller& who) const;
  grpc::Status check_device(v1::Device d) const;
  std::string new_id(char prefix);
  grpc::Status sweep_of(const std::string& id, const Caller& who, v1::Sweep* out);
  static grpc::Status not_found_job(const std::string& id);
  std::optional<v1::Job> job_with_live_progress(const std::string& id);
  // The stored job when `who` may see it (another user's job is NOT_FOUND, as an unknown one).
  std::optional<StoredJob> visible_job(const std::string& id, const Caller& who);

  JobStore& store_;
  JobEventHub& hub_;
  Scheduler& scheduler_;
  ServiceSettings settings_;
  std::shared_ptr<spdlog::logger> log_;
  std::atomic<bool> shutting_down_{false};
  std::mutex submit_mu_;  // one submission at a time: the queue limit and ids stay exact
};

// Particles [first, first + count) of every `stride`-th particle of `f`, as one chunk.
v1::FrameChunk frame_chunk(const Frame& f, std::size_t stride, std::size_t first, std::size_t count,
                           std::size_t total);

}  // namespace sph::server
