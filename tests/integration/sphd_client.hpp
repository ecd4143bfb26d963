#pragma once
// What the sphd tests do as a client: a test's folder, the quick-start case made small, and one
// helper per call (submit, get, wait for a state, watch to the end, fetch a file).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sph/caselib/case_file.hpp"
#include "sph/v1/service.grpc.pb.h"

namespace sph::test {

using namespace std::chrono_literals;

inline std::filesystem::path work_dir(const std::string& name) {
  return std::filesystem::path(SPH_TEST_WORK_DIR) / name;
}

// The quick-start dam break, coarse (about 1,700 particles): ~0.5 s of wall time per 0.1 s.
inline v1::CaseSpec demo(double end_time, double dp = 0.04) {
  auto c = caselib::load_case_file(std::string(SPH_CASES_DIR) + "/demo.yaml");
  c.set_particle_spacing(dp);
  c.mutable_time()->set_end_time(end_time);
  c.mutable_time()->set_output_interval(std::min(0.05, end_time));
  return c;
}

inline v1::Job submit(v1::SimulationService::Stub& stub, const v1::CaseSpec& spec, grpc::Status* status = nullptr,
               const std::string& token = "") {
  grpc::ClientContext ctx;
  if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
  v1::SubmitCaseRequest req;
  *req.mutable_spec() = spec;
  req.set_device(v1::DEVICE_CPU);
  v1::SubmitCaseResponse resp;
  const auto s = stub.SubmitCase(&ctx, req, &resp);
  if (status) *status = s;
  else EXPECT_TRUE(s.ok()) << s.error_message();
  return resp.job();
}

inline v1::Job get(v1::SimulationService::Stub& stub, const std::string& id) {
  grpc::ClientContext ctx;
  v1::GetJobRequest req;
  req.set_id(id);
  v1::GetJobResponse resp;
  const auto s = stub.GetJob(&ctx, req, &resp);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return resp.job();
}

// A call by id as the holder of `token` ("" none), when its status is what matters.
template <class Request, class Response, class Method>
grpc::Status call_by_id(v1::SimulationService::Stub& stub, Method method, const std::string& id,
                        const std::string& token) {
  grpc::ClientContext ctx;
  if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
  Request req;
  req.set_id(id);
  Response ignored;
  return (stub.*method)(&ctx, req, &ignored);
}
inline grpc::Status cancel(v1::SimulationService::Stub& stub, const std::string& id, const std::string& token = "") {
  return call_by_id<v1::CancelJobRequest, v1::CancelJobResponse>(stub, &v1::SimulationService::Stub::CancelJob, id, token);
}
inline grpc::Status get_status(v1::SimulationService::Stub& stub, const std::string& id, const std::string& token = "") {
  return call_by_id<v1::GetJobRequest, v1::GetJobResponse>(stub, &v1::SimulationService::Stub::GetJob, id, token);
}

inline bool ended(v1::JobState s) { return s == v1::JOB_STATE_COMPLETED || s == v1::JOB_STATE_FAILED || s == v1::JOB_STATE_CANCELLED; }

// Waits (up to `timeout`) until `pred(job)` holds.
template <class Pred>
v1::Job wait_for(v1::SimulationService::Stub& stub, const std::string& id, Pred pred, std::chrono::seconds timeout = 120s) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  v1::Job j;
  while (std::chrono::steady_clock::now() < until) {
    j = get(stub, id);
    if (pred(j)) return j;
    std::this_thread::sleep_for(50ms);
  }
  ADD_FAILURE() << "job " << id << " did not reach the awaited state; it is " << v1::JobState_Name(j.state());
  return j;
}

// Every numbered event of a watch from `after` on, to the final one (or the stream's end); the
// status events (the job as it stands, and heartbeats) too with `with_status`.
inline std::vector<v1::JobEvent> watch(v1::SimulationService::Stub& stub, const std::string& id, std::int64_t after = 0,
                                long frame_budget = 0, grpc::Status* status = nullptr, bool with_status = false,
                                double heartbeat_s = 0) {
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 180s);
  v1::WatchJobRequest req;
  req.set_id(id);
  req.set_after_sequence(after);
  req.set_frame_particle_budget(frame_budget);
  req.set_heartbeat_s(heartbeat_s);
  auto stream = stub.WatchJob(&ctx, req);
  std::vector<v1::JobEvent> out;
  v1::WatchJobResponse r;
  while (stream->Read(&r))
    if (with_status || !r.event().has_status()) out.push_back(r.event());
  const auto s = stream->Finish();
  if (status) *status = s;
  return out;
}

// One FetchFile call: the file's bytes from `offset` into `data` (when given), and its status.
inline grpc::Status fetch_file(v1::SimulationService::Stub& stub, const std::string& id, const std::string& name,
                               std::string* data = nullptr, std::int64_t offset = 0) {
  grpc::ClientContext ctx;
  v1::FetchFileRequest req;
  req.set_job_id(id);
  req.set_name(name);
  req.set_offset(offset);
  auto stream = stub.FetchFile(&ctx, req);
  v1::FetchFileResponse c;
  while (stream->Read(&c))
    if (data) *data += c.data();
  return stream->Finish();
}

inline std::string fetch(v1::SimulationService::Stub& stub, const std::string& id, const std::string& name, std::int64_t offset = 0) {
  std::string data;
  EXPECT_TRUE(fetch_file(stub, id, name, &data, offset).ok());
  return data;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace sph::test
