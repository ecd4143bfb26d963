#include "sph/server/simulation_service.hpp"

#include "sph/server/rpc_errors.hpp"

namespace sph::server {

Refused SimulationService::caller(grpc::ServerContext* ctx, Caller& who) const {
  const auto& md = ctx->client_metadata();
  const auto it = md.find("authorization");
  if (it == md.end()) return service_.authenticate(nullptr, who);
  const std::string value(it->second.data(), it->second.size());
  return service_.authenticate(&value, who);
}

// Each unary call: the caller, then the service, and the refusal (if any) as the status.
#define SPH_UNARY(Method, call)                                                                     \
  grpc::Status SimulationService::Method(grpc::ServerContext* ctx, const v1::Method##Request* req, \
                                         v1::Method##Response* out) {                              \
    Caller who;                                                                                    \
    if (auto r = caller(ctx, who)) return to_status(r);                                            \
    return to_status(service_.call(who, req, out));                                                \
  }
SPH_UNARY(SubmitCase, submit_case)
SPH_UNARY(SubmitSweep, submit_sweep)
SPH_UNARY(GetJob, get_job)
SPH_UNARY(ListJobs, list_jobs)
SPH_UNARY(GetSweep, get_sweep)
SPH_UNARY(CancelJob, cancel_job)
#undef SPH_UNARY

grpc::Status SimulationService::WatchJob(grpc::ServerContext* ctx, const v1::WatchJobRequest* req,
                                         grpc::ServerWriter<v1::WatchJobResponse>* writer) {
  Caller who;
  if (auto r = caller(ctx, who)) return to_status(r);
  return to_status(service_.watch_job(
      who, req,
      [writer](const v1::JobEvent& e) {
        v1::WatchJobResponse r;
        *r.mutable_event() = e;
        return writer->Write(r);
      },
      [ctx] { return ctx->IsCancelled(); }));
}

grpc::Status SimulationService::FetchFile(grpc::ServerContext* ctx, const v1::FetchFileRequest* req,
                                          grpc::ServerWriter<v1::FetchFileResponse>* writer) {
  Caller who;
  if (auto r = caller(ctx, who)) return to_status(r);
  return to_status(service_.fetch_file(
      who, req, [writer](const v1::FetchFileResponse& c) { return writer->Write(c); },
      [ctx] { return ctx->IsCancelled(); }));
}

}  // namespace sph::server
