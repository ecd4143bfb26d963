#pragma once
// sph.v1.SimulationService (proto/sph/v1/service.proto) on the gRPC synchronous server: each
// call authenticated from its `authorization` metadata, handed to the JobService, and its
// refusal turned into a status with google.rpc details. Each RPC runs on one of gRPC's
// threads; a watcher's stream blocks only its own thread.
#include "sph/server/job_service.hpp"
#include "sph/v1/service.grpc.pb.h"

namespace sph::server {

class SimulationService final : public v1::SimulationService::Service {
 public:
  explicit SimulationService(JobService& service) : service_(service) {}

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
  Refused caller(grpc::ServerContext* ctx, Caller& who) const;
  JobService& service_;
};

}  // namespace sph::server
