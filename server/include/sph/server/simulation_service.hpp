#pragma once
// sph.v1.Simulation (proto/sph/v1/service.proto) on the gRPC synchronous server: admission,
// the queue, watching and fetching. Each RPC runs on one of gRPC's threads; a watcher's
// stream blocks only its own thread.
#include <spdlog/logger.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"
#include "sph/server/scheduler.hpp"
#include "sph/v1/service.grpc.pb.h"

namespace sph::server {

struct ServiceSettings {
  std::filesystem::path jobs_dir;
  std::string token;  // "" : no token asked
  int gpus = 0;
  int max_queued = 1000;
  long max_particles = 10'000'000;
};

class SimulationService final : public v1::Simulation::Service {
 public:
  SimulationService(JobStore& store, JobEventHub& hub, Scheduler& scheduler, ServiceSettings settings,
                    std::shared_ptr<spdlog::logger> log);

  // From now on every call is refused with UNAVAILABLE and open streams end.
  void begin_shutdown();

  grpc::Status SubmitCase(grpc::ServerContext*, const v1::SubmitCaseRequest*, v1::Job*) override;
  grpc::Status SubmitSweep(grpc::ServerContext*, const v1::SubmitSweepRequest*, v1::Sweep*) override;
  grpc::Status GetJob(grpc::ServerContext*, const v1::GetJobRequest*, v1::Job*) override;
  grpc::Status ListJobs(grpc::ServerContext*, const v1::ListJobsRequest*, v1::ListJobsResponse*) override;
  grpc::Status GetSweep(grpc::ServerContext*, const v1::GetSweepRequest*, v1::Sweep*) override;
  grpc::Status CancelJob(grpc::ServerContext*, const v1::CancelJobRequest*, v1::Job*) override;
  grpc::Status WatchJob(grpc::ServerContext*, const v1::WatchJobRequest*, grpc::ServerWriter<v1::JobEvent>*) override;
  grpc::Status FetchFile(grpc::ServerContext*, const v1::FetchFileRequest*, grpc::ServerWriter<v1::FileChunk>*) override;

 private:
  grpc::Status admit(grpc::ServerContext* ctx) const;  // token and shutdown
  grpc::Status check_device(v1::Device d) const;
  std::string new_id(char prefix);
  grpc::Status sweep_of(const std::string& id, v1::Sweep* out);
  std::optional<v1::Job> job_with_live_progress(const std::string& id);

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
