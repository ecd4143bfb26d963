#include "remote_commands.hpp"

#include <google/protobuf/util/json_util.h>
#include <grpcpp/grpcpp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "progress_display.hpp"
#include "sph/caselib/case_file.hpp"
#include "sph/caselib/regime_map.hpp"
#include "sph/v1/service.grpc.pb.h"

namespace sph::cli {
namespace {

// Protobuf's JSON mapping writes 64-bit integers as strings ("6518"); jq, pandas and a
// dashboard want numbers, so each one a double holds exactly (|v| < 2^53) becomes one.
void int64_as_numbers(nlohmann::json& j, const google::protobuf::Descriptor* d) {
  using google::protobuf::FieldDescriptor;
  auto number = [](nlohmann::json& v) {
    if (!v.is_string()) return;
    try {
      std::size_t used = 0;
      const long long n = std::stoll(v.get<std::string>(), &used);
      if (used == v.get<std::string>().size() && std::llabs(n) < (1LL << 53)) v = n;
    } catch (const std::exception&) {
    }
  };
  for (int i = 0; i < d->field_count(); ++i) {
    const FieldDescriptor* f = d->field(i);
    if (!j.is_object() || !j.contains(f->name())) continue;
    nlohmann::json& v = j[f->name()];
    const bool wide = f->cpp_type() == FieldDescriptor::CPPTYPE_INT64 || f->cpp_type() == FieldDescriptor::CPPTYPE_UINT64;
    if (f->is_map()) {
      const FieldDescriptor* value = f->message_type()->map_value();
      for (auto& [k, x] : v.items()) {
        if (value->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) int64_as_numbers(x, value->message_type());
        else if (value->cpp_type() == FieldDescriptor::CPPTYPE_INT64 || value->cpp_type() == FieldDescriptor::CPPTYPE_UINT64) number(x);
      }
    } else if (f->is_repeated() && v.is_array()) {
      for (auto& x : v) {
        if (wide) number(x);
        else if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) int64_as_numbers(x, f->message_type());
      }
    } else if (wide) {
      number(v);
    } else if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      int64_as_numbers(v, f->message_type());
    }
  }
}

// A message as JSON: protobuf's mapping (enums by name, proto field names, Timestamps as
// RFC 3339), parsed and written again by the JSON library with int64s as numbers.
std::string to_json(const google::protobuf::Message& m) {
  std::string out;
  google::protobuf::util::JsonPrintOptions o;
  o.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(m, &out, o);
  nlohmann::json j = nlohmann::json::parse(out);
  int64_as_numbers(j, m.GetDescriptor());
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::unique_ptr<v1::SimulationService::Stub> connect(const RemoteOptions& r) {
  std::shared_ptr<grpc::ChannelCredentials> creds;
  if (!r.tls_ca.empty() || r.tls) {
    grpc::SslCredentialsOptions o;
    if (!r.tls_ca.empty()) {
      std::ifstream f(r.tls_ca);
      if (!f) throw caselib::CaseError({{"--tls-ca", r.tls_ca, "cannot read the file"}});
      std::stringstream ss;
      ss << f.rdbuf();
      o.pem_root_certs = ss.str();
      if (o.pem_root_certs.find("-----BEGIN CERTIFICATE-----") == std::string::npos)
        throw caselib::CaseError({{"--tls-ca", r.tls_ca, "is not a PEM certificate (-----BEGIN CERTIFICATE-----)"}});
    }
    creds = grpc::SslCredentials(o);
  } else {
    creds = grpc::InsecureChannelCredentials();
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(16 << 20);
  return v1::SimulationService::NewStub(grpc::CreateCustomChannel(r.server, creds, args));
}

void prepare(grpc::ClientContext& ctx, const RemoteOptions& r, double deadline_s = 0) {
  if (!r.token.empty()) ctx.AddMetadata("authorization", "Bearer " + r.token);
  if (deadline_s > 0)
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(long(deadline_s * 1000)));
}

std::string grpc_code_name(grpc::StatusCode c) {
  static const char* names[] = {"OK", "CANCELLED", "UNKNOWN", "INVALID_ARGUMENT", "DEADLINE_EXCEEDED", "NOT_FOUND",
                                "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
                                "ABORTED", "OUT_OF_RANGE", "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS",
                                "UNAUTHENTICATED"};
  const int i = int(c);
  return i >= 0 && i < int(std::size(names)) ? names[i] : std::to_string(i);
}

// A file name a server may hand the client: a plain name in the fetch folder, never a path.
bool plain_file_name(const std::string& n) {
  if (n.empty() || n.size() > 128 || n == "." || n == "..") return false;
  return std::all_of(n.begin(), n.end(),
                     [](unsigned char c) { return std::isalnum(c) || c == '.' || c == '_' || c == '-'; });
}

// A failed call: the daemon's message, and the exit code its status maps to.
int report(const grpc::Status& s, const RemoteOptions& r, const std::string& what) {
  int code = 5;
  switch (s.error_code()) {
    case grpc::StatusCode::INVALID_ARGUMENT: code = 2; break;
    case grpc::StatusCode::UNAVAILABLE:
    case grpc::StatusCode::DEADLINE_EXCEEDED: code = 4; break;
    case grpc::StatusCode::INTERNAL:
    case grpc::StatusCode::UNKNOWN: code = 3; break;
    default: code = 5;
  }
  std::string msg = s.error_message();
  if (code == 4) {
    // A plaintext client on a TLS port (or the reverse) sees the connection dropped at the
    // handshake, not a refused connection: say so rather than ask whether sphd runs.
    const bool handshake = msg.find("Socket closed") != std::string::npos ||
                           msg.find("handshake") != std::string::npos ||
                           msg.find("Connection reset") != std::string::npos ||
                           msg.find("SSL") != std::string::npos;
    const bool tls = r.tls || !r.tls_ca.empty();
    msg = "cannot reach sphd at " + r.server + " (" + msg + "); " +
          (handshake ? (tls ? "it answers but not over TLS, or its certificate is not trusted (--tls-ca)"
                            : "it answers but the connection was dropped: does it serve TLS? (--tls, --tls-ca)")
                     : std::string("is it running? (--server, SPH_SERVER)"));
  }
  if (r.json) {
    const nlohmann::json j = {{"status", "error"}, {"code", grpc_code_name(s.error_code())}, {"what", what}, {"message", msg}};
    std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    std::fprintf(stderr, "sphctl %s: %s\n", what.c_str(), msg.c_str());
  }
  return code;
}

std::string state_name(v1::JobState s) {
  std::string n = v1::JobState_Name(s);
  if (n.rfind("JOB_STATE_", 0) == 0) n = n.substr(10);
  for (auto& c : n) c = char(std::tolower(c));
  return n;
}

std::string when(const google::protobuf::Timestamp& at) {
  if (at.seconds() <= 0) return "-";
  const std::time_t t = std::time_t(at.seconds());
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return b;
}

// A Get call by id with a 30 s deadline: `call` is the stub's method, `field` the response's
// accessor of what it carries (job or sweep).
template <class Request, class Response, class Call, class Field, class Out>
grpc::Status get_by_id(v1::SimulationService::Stub& stub, const RemoteOptions& r, const std::string& id, Call call,
                       Field field, Out* out) {
  grpc::ClientContext ctx;
  prepare(ctx, r, 30);
  Request req;
  req.set_id(id);
  Response resp;
  const auto s = (stub.*call)(&ctx, req, &resp);
  *out = (resp.*field)();
  return s;
}

grpc::Status get_job(v1::SimulationService::Stub& stub, const RemoteOptions& r, const std::string& id, v1::Job* out) {
  return get_by_id<v1::GetJobRequest, v1::GetJobResponse>(stub, r, id, &v1::SimulationService::Stub::GetJob,
                                                          &v1::GetJobResponse::job, out);
}

grpc::Status get_sweep(v1::SimulationService::Stub& stub, const RemoteOptions& r, const std::string& id, v1::Sweep* out) {
  return get_by_id<v1::GetSweepRequest, v1::GetSweepResponse>(stub, r, id, &v1::SimulationService::Stub::GetSweep,
                                                              &v1::GetSweepResponse::sweep, out);
}

int exit_code_of(const v1::Job& j) { return j.state() == v1::JOB_STATE_COMPLETED ? 0 : 1; }

void print_result(const v1::Job& j) {
  const auto& r = j.result();
  std::printf("job %s: %s\n", j.id().c_str(), state_name(j.state()).c_str());
  if (r.has_failure() && !r.failure().limit().empty())
    std::printf("stopped by: %s (%s)\n", r.failure().limit().c_str(), r.failure().message().c_str());
  std::printf("device: %s\n", r.device().c_str());
  std::printf("particles: %lld  steps: %lld  t_end: %.6g s  wall: %.2f s  particle-steps/s: %.4g\n",
              static_cast<long long>(r.particles()), static_cast<long long>(r.steps()), r.t_end(), r.wall_s(),
              r.particle_steps_per_s());
  std::printf("max |rho/rho0 - 1|: %.3e  governing dt limit: %s\n", r.max_density_error(), r.governing_dt_limit().c_str());
  for (const auto& [k, v] : r.errors()) std::printf("error %s: %.6g\n", k.c_str(), v);
  if (!r.regime().empty()) std::printf("regime: %s (%s)\n", r.regime().c_str(), r.regime_reason().c_str());
  if (j.files_size() > 0) {
    std::string files;
    for (const auto& f : j.files()) files += (files.empty() ? "" : " ") + f;
    std::printf("files: %s (sphctl fetch %s -o DIR)\n", files.c_str(), j.id().c_str());
  }
}

Progress from_event(const v1::ProgressEvent& e) {
  Progress p;
  p.step = e.step();
  p.time = e.time();
  p.end_time = e.end_time();
  p.dt = e.dt();
  p.dt_limit = e.dt_limit();
  p.wall_s = e.wall_s();
  p.eta_s = e.eta_s();
  p.particle_steps_per_s = e.particle_steps_per_s();
  p.max_density_error = e.max_density_error();
  p.kinetic_energy = e.kinetic_energy();
  return p;
}

// Follows a job to its end, reconnecting (from the last sequence seen) while the daemon is away.
// Returns the final job, or the status that ended the watch.
grpc::Status follow(v1::SimulationService::Stub& stub, const RemoteOptions& r, const std::string& id, const WatchOptions& w,
                    v1::Job* final_job) {
  ProgressDisplay display(r.json ? stderr : stdout, r.plain);
  std::int64_t after = 0;
  std::int64_t frame_particles = 0;
  v1::JobState shown_state = v1::JOB_STATE_UNSPECIFIED;
  auto lost_since = std::chrono::steady_clock::now();
  bool lost = false;
  for (;;) {
    grpc::ClientContext ctx;
    prepare(ctx, r);
    v1::WatchJobRequest req;
    req.set_id(id);
    req.set_after_sequence(after);
    req.set_frame_particle_budget(w.frame_budget);
    req.set_frame_min_interval_s(w.frame_interval_s);
    auto stream = stub.WatchJob(&ctx, req);
    v1::WatchJobResponse response;
    while (stream->Read(&response)) {
      const v1::JobEvent& e = response.event();
      if (lost) display.on_log("sphctl: reconnected; going on from event " + std::to_string(after));
      lost = false;
      if (!e.has_status()) after = std::max(after, e.sequence());
      if (e.has_status()) {
        // Said once per state: a queued job's heartbeats would otherwise repeat it.
        if (e.status().state() != shown_state && e.status().state() == v1::JOB_STATE_QUEUED)
          display.on_log("job " + id + ": queued, waiting for a free GPU or CPU slot");
        shown_state = e.status().state();
        continue;
      }
      if (e.has_frame()) {
        frame_particles += e.frame().pressure_size();
        if (e.frame().last()) {
          display.on_log("frame " + std::to_string(e.frame().frame()) + " t=" + std::to_string(e.frame().time()) +
                         " s: " + std::to_string(frame_particles) + " particles");
          frame_particles = 0;
        }
      } else if (e.has_progress()) display.on_progress(from_event(e.progress()));
      else if (e.has_log()) display.on_log(e.log().level() == "info" ? e.log().text() : e.log().level() + ": " + e.log().text());
      else if (e.has_finished()) {
        display.finish();
        *final_job = e.finished();
        ctx.TryCancel();
        return grpc::Status::OK;
      }
    }
    const grpc::Status s = stream->Finish();
    // A daemon going down answers UNAVAILABLE, or cuts open streams (CANCELLED): both mean
    // "come back later", and the watch goes on from the last event it saw.
    if (s.error_code() != grpc::StatusCode::UNAVAILABLE && s.error_code() != grpc::StatusCode::CANCELLED) {
      display.finish();
      return s.ok() ? grpc::Status(grpc::StatusCode::INTERNAL, "the stream ended before the job did") : s;
    }
    if (!lost) {
      lost = true;
      lost_since = std::chrono::steady_clock::now();
      display.on_log("sphctl: lost the daemon (" + s.error_message() + "); reconnecting");
    }
    if (std::chrono::steady_clock::now() - lost_since > std::chrono::duration<double>(w.reconnect_timeout_s)) {
      display.finish();
      return s;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

int finish_watch(v1::SimulationService::Stub& stub, const RemoteOptions& r, const std::string& id, const WatchOptions& w,
                 const std::string& fetch_dir) {
  v1::Job job;
  const auto s = follow(stub, r, id, w, &job);
  if (!s.ok()) return report(s, r, "watch " + id);
  if (r.json) std::cout << to_json(job);
  else print_result(job);
  if (!fetch_dir.empty()) {
    const int rc = remote_fetch(r, id, fetch_dir, {});
    if (rc != 0) return rc;
  }
  return exit_code_of(job);
}

}  // namespace

v1::Device parse_device(const std::string& s) {
  if (s == "cpu") return v1::DEVICE_CPU;
  if (s == "cuda") return v1::DEVICE_CUDA;
  return v1::DEVICE_AUTO;
}

int remote_submit(const RemoteOptions& r, const v1::CaseSpec& spec, const SubmitOptions& s, const WatchOptions& w) {
  auto stub = connect(r);
  v1::SubmitCaseRequest req;
  *req.mutable_spec() = spec;
  req.set_priority(s.priority);
  req.set_device(s.device);
  req.set_label(s.label);
  if (s.cluster.ByteSizeLong() > 0) *req.mutable_cluster() = s.cluster;
  grpc::ClientContext ctx;
  prepare(ctx, r, 60);
  v1::SubmitCaseResponse resp;
  const auto st = stub->SubmitCase(&ctx, req, &resp);
  const v1::Job& job = resp.job();
  if (!st.ok()) return report(st, r, "submit");
  if (!s.watch) {
    if (r.json) std::cout << to_json(job);
    else std::printf("%s\n", job.id().c_str());
    return 0;
  }
  if (!r.json) std::printf("job %s queued (%s)\n", job.id().c_str(), job.name().c_str());
  return finish_watch(*stub, r, job.id(), w, s.fetch_dir);
}

int remote_sweep(const RemoteOptions& r, v1::SubmitSweepRequest req, bool watch) {
  auto stub = connect(r);
  grpc::ClientContext ctx;
  prepare(ctx, r, 300);
  v1::SubmitSweepResponse resp;
  const auto st = stub->SubmitSweep(&ctx, req, &resp);
  v1::Sweep sweep = resp.sweep();
  if (!st.ok()) return report(st, r, "sweep");
  if (!watch) {
    if (r.json) std::cout << to_json(sweep);
    else {
      std::printf("sweep %s: %d jobs queued\n", sweep.id().c_str(), sweep.total());
      for (const auto& id : sweep.job_ids()) std::printf("%s\n", id.c_str());
    }
    return 0;
  }
  // Watching a sweep: a line per job as it ends, then the sweep's totals.
  if (!r.json) std::printf("sweep %s: %d jobs queued\n", sweep.id().c_str(), sweep.total());
  int worst = 0;
  for (const auto& id : sweep.job_ids()) {
    RemoteOptions quiet = r;
    quiet.plain = true;
    v1::Job job;
    WatchOptions w;
    const auto s = follow(*stub, quiet, id, w, &job);
    if (!s.ok()) return report(s, r, "watch " + id);
    worst = std::max(worst, exit_code_of(job));
    if (!r.json) std::printf("%s %s\n", id.c_str(), state_name(job.state()).c_str());
  }
  if (const auto s = get_sweep(*stub, r, sweep.id(), &sweep); !s.ok()) return report(s, r, "sweep");
  if (r.json) std::cout << to_json(sweep);
  else {
    std::printf("sweep %s: %d completed, %d failed or cancelled, of %d\n", sweep.id().c_str(), sweep.completed(),
                sweep.failed(), sweep.total());
    if (!sweep.study_error().empty())
      std::printf("observed order of %s: %.3f\n", sweep.study_error().c_str(), sweep.observed_order());
  }
  return worst;
}

int remote_watch(const RemoteOptions& r, const std::string& job_id, const WatchOptions& w) {
  auto stub = connect(r);
  return finish_watch(*stub, r, job_id, w, "");
}

int remote_list(const RemoteOptions& r, const std::vector<std::string>& states, const std::string& sweep_id, int limit) {
  auto stub = connect(r);
  v1::ListJobsRequest req;
  for (const auto& s : states) {
    std::string up = "JOB_STATE_" + s;
    for (auto& c : up) c = char(std::toupper(c));
    v1::JobState st;
    if (!v1::JobState_Parse(up, &st) || st == v1::JOB_STATE_UNSPECIFIED) {
      std::fprintf(stderr, "sphctl list: --state '%s' is not one of queued, running, completed, failed, cancelled\n",
                   s.c_str());
      return 2;
    }
    req.add_states(st);
  }
  req.set_sweep_id(sweep_id);
  req.set_limit(limit);
  grpc::ClientContext ctx;
  prepare(ctx, r, 30);
  v1::ListJobsResponse resp;
  if (const auto s = stub->ListJobs(&ctx, req, &resp); !s.ok()) return report(s, r, "list");
  if (r.json) {
    std::cout << to_json(resp);
    return 0;
  }
  std::printf("%-12s %-10s %6s  %-24s %-12s %-10s %-20s %s\n", "ID", "STATE", "DONE", "NAME", "SWEEP", "OWNER",
              "SUBMITTED", "LABEL");
  for (const auto& j : resp.jobs())
    std::printf("%-12s %-10s %5.1f%%  %-24s %-12s %-10s %-20s %s\n", j.id().c_str(), state_name(j.state()).c_str(),
                100 * j.progress(), j.name().c_str(), j.sweep_id().empty() ? "-" : j.sweep_id().c_str(),
                j.owner().empty() ? "-" : j.owner().c_str(), when(j.submit_time()).c_str(), j.label().c_str());
  return 0;
}

int remote_show(const RemoteOptions& r, const std::string& id) {
  auto stub = connect(r);
  if (!id.empty() && id[0] == 's') {
    v1::Sweep sw;
    if (const auto s = get_sweep(*stub, r, id, &sw); !s.ok()) return report(s, r, "show");
    std::cout << to_json(sw);
    return 0;
  }
  v1::Job j;
  if (const auto s = get_job(*stub, r, id, &j); !s.ok()) return report(s, r, "show");
  if (r.json) {
    std::cout << to_json(j);
    return 0;
  }
  std::printf("job %s: %s (%.1f%%)\nname: %s  label: %s  priority: %d  sweep: %s  owner: %s\n", j.id().c_str(),
              state_name(j.state()).c_str(), 100 * j.progress(), j.name().c_str(), j.label().c_str(), j.priority(),
              j.sweep_id().empty() ? "-" : j.sweep_id().c_str(), j.owner().empty() ? "-" : j.owner().c_str());
  for (const auto& o : j.overrides()) std::printf("override: %s = %s\n", o.path().c_str(), o.value().c_str());
  if (!j.cluster_job().empty())
    std::printf("Slurm job: %s%s\n", j.cluster_job().c_str(),
                j.requeues() ? ("  (sent again " + std::to_string(j.requeues()) + " time(s))").c_str() : "");
  std::printf("submitted: %s  started: %s  finished: %s\n", when(j.submit_time()).c_str(),
              when(j.start_time()).c_str(), when(j.end_time()).c_str());
  if (j.has_result()) print_result(j);
  return 0;
}

int remote_cancel(const RemoteOptions& r, const std::string& job_id) {
  auto stub = connect(r);
  grpc::ClientContext ctx;
  prepare(ctx, r, 30);
  v1::CancelJobRequest req;
  req.set_id(job_id);
  v1::CancelJobResponse resp;
  if (const auto s = stub->CancelJob(&ctx, req, &resp); !s.ok()) return report(s, r, "cancel");
  const v1::Job& j = resp.job();
  if (r.json) std::cout << to_json(j);
  else std::printf("job %s: %s\n", j.id().c_str(),
                   j.state() == v1::JOB_STATE_RUNNING ? "stopping (it ends at its next step)" : state_name(j.state()).c_str());
  return 0;
}

int remote_fetch(const RemoteOptions& r, const std::string& job_id, const std::string& dir,
                 const std::vector<std::string>& names) {
  auto stub = connect(r);
  std::vector<std::string> files = names;
  if (files.empty()) {
    v1::Job j;
    if (const auto s = get_job(*stub, r, job_id, &j); !s.ok()) return report(s, r, "fetch");
    files.assign(j.files().begin(), j.files().end());
    if (files.empty()) {
      std::fprintf(stderr, "sphctl fetch: job %s has no result files yet (%s)\n", job_id.c_str(),
                   state_name(j.state()).c_str());
      return 5;
    }
  }
  // No path from the wire (nor from --file) leaves `dir`.
  for (const auto& name : files)
    if (!plain_file_name(name)) {
      std::fprintf(stderr, "sphctl fetch: '%s' is not a plain file name (letters, digits, '.', '_', '-'); refused\n",
                   caselib::clamp_echo(name, 120).c_str());
      return names.empty() ? 5 : 2;
    }
  std::filesystem::create_directories(dir);
  for (const auto& name : files) {
    const auto part = std::filesystem::path(dir) / (name + ".part");
    // A .part left by a broken download is resumed from its size.
    std::int64_t offset = std::filesystem::exists(part) ? std::int64_t(std::filesystem::file_size(part)) : 0;
    std::ofstream out(part, std::ios::binary | std::ios::app);
    grpc::ClientContext ctx;
    prepare(ctx, r);
    v1::FetchFileRequest req;
    req.set_job_id(job_id);
    req.set_name(name);
    req.set_offset(offset);
    auto stream = stub->FetchFile(&ctx, req);
    v1::FetchFileResponse c;
    while (stream->Read(&c)) {
      out.write(c.data().data(), std::streamsize(c.data().size()));
      offset += std::int64_t(c.data().size());
    }
    out.close();
    const auto s = stream->Finish();
    if (!s.ok()) {
      if (s.error_code() == grpc::StatusCode::OUT_OF_RANGE) std::filesystem::remove(part);  // stale .part
      return report(s, r, "fetch " + name);
    }
    std::filesystem::rename(part, std::filesystem::path(dir) / name);
    if (!r.json) std::printf("%s (%lld bytes)\n", (std::filesystem::path(dir) / name).c_str(), static_cast<long long>(offset));
  }
  if (!r.json && std::find(files.begin(), files.end(), "frames.xdmf") != files.end())
    std::printf("ParaView: open %s\n", std::filesystem::absolute(std::filesystem::path(dir) / "frames.xdmf").lexically_normal().c_str());
  return 0;
}

int remote_regime_map(const RemoteOptions& r, RegimeMapRequest m) {
  const std::string& sweep_id = m.sweep_id;
  std::string& x_path = m.x_path;
  std::string& y_path = m.y_path;
  const std::string& dir = m.dir;
  auto stub = connect(r);
  v1::Sweep sweep;
  if (const auto s = get_sweep(*stub, r, sweep_id, &sweep); !s.ok()) return report(s, r, "regime-map");
  std::vector<caselib::RegimePoint> points;
  for (const auto& id : sweep.job_ids()) {
    v1::Job j;
    if (const auto s = get_job(*stub, r, id, &j); !s.ok()) return report(s, r, "regime-map");
    if (x_path.empty() && j.overrides_size() >= 1) x_path = j.overrides(0).path();
    if (y_path.empty() && j.overrides_size() >= 2) y_path = j.overrides(1).path();
    caselib::RegimePoint p;
    p.job_id = id;
    p.state = state_name(j.state());
    p.regime = j.result().regime();
    p.reason = j.result().regime_reason();
    bool have_x = false, have_y = false;
    for (const auto& o : j.overrides()) {
      try {
        if (o.path() == x_path) p.x = std::stod(o.value()), have_x = true;
        if (o.path() == y_path) p.y = std::stod(o.value()), have_y = true;
      } catch (const std::exception&) {
        std::fprintf(stderr, "sphctl regime-map: %s = '%s' is not a number\n", o.path().c_str(), o.value().c_str());
        return 2;
      }
    }
    if (!have_x || !have_y) {
      std::fprintf(stderr, "sphctl regime-map: job %s does not vary %s and %s (--x, --y name the two fields)\n",
                   id.c_str(), x_path.c_str(), y_path.c_str());
      return 2;
    }
    points.push_back(p);
  }
  const auto title = [&](const std::string& path, const std::string& given) {
    if (!given.empty()) return given;
    for (const auto& a : sweep.axes())
      if (a.path() == path && !a.label().empty()) return a.label();
    return path + " (m/s)";
  };
  std::optional<caselib::ReferenceMap> reference;
  if (!m.reference.empty()) {
    try {
      reference = caselib::read_reference_map(m.reference);
    } catch (const caselib::CaseError& e) {
      std::fprintf(stderr, "sphctl regime-map: --reference %s\n", e.what());
      return 2;
    }
  }
  std::filesystem::create_directories(dir);
  caselib::RegimeMapAxes axes{x_path, y_path, title(x_path, m.x_label), title(y_path, m.y_label), !m.linear};
  const auto csv = (std::filesystem::path(dir) / "regime_map.csv").string();
  const auto svg = (std::filesystem::path(dir) / "regime_map.svg").string();
  caselib::write_regime_map_csv(points, axes, csv);
  caselib::write_regime_map_svg(points, axes, "Flow-pattern map, sweep " + sweep_id, svg, reference ? &*reference : nullptr);
  if (r.json) {
    std::cout << nlohmann::json{{"csv", csv}, {"svg", svg}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return 0;
  }
  std::printf("%-12s %12s %12s  %-10s %s\n", "JOB", "x", "y", "STATE", "REGIME");
  for (const auto& p : points)
    std::printf("%-12s %12.4g %12.4g  %-10s %s\n", p.job_id.c_str(), p.x, p.y, p.state.c_str(),
                p.regime.empty() ? "-" : p.regime.c_str());
  std::printf("table: %s\nmap: %s\n", csv.c_str(), svg.c_str());
  return 0;
}

v1::SubmitSweepRequest load_sweep_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw caselib::CaseError({{"", "", path + ": " + e.what()}});
  }
  if (!root.IsMap()) throw caselib::CaseError({{"", "", path + ": a sweep file is a map (case, grid or points, ...)"}});
  v1::SubmitSweepRequest req;
  for (const auto& kv : root) {
    const auto k = kv.first.as<std::string>();
    if (k != "case" && k != "set" && k != "grid" && k != "points" && k != "label" && k != "priority" && k != "device" &&
        k != "study_error" && k != "cluster")
      throw caselib::CaseError({{k, "", "unknown key of a sweep file (case, set, grid, points, label, priority, device, "
                                     "study_error, cluster)"}});
  }
  if (!root["case"]) throw caselib::CaseError({{"case", "", "required: the base case file (relative to the sweep file)"}});
  auto case_path = std::filesystem::path(root["case"].as<std::string>());
  if (case_path.is_relative()) case_path = std::filesystem::path(path).parent_path() / case_path;
  *req.mutable_base() = caselib::load_case_file(case_path.string());
  const auto scalar = [](const YAML::Node& n) {
    if (n.IsScalar()) return n.as<std::string>();
    YAML::Emitter e;
    e << YAML::Flow << n;
    return std::string(e.c_str());
  };
  // `set`: overrides of the base case that every point shares (a spacing, a span).
  if (const auto common = root["set"]) {
    if (!common.IsMap()) throw caselib::CaseError({{"set", "", "a map of field path (or parameter) to value"}});
    for (const auto& kv : common) caselib::set_field(*req.mutable_base(), kv.first.as<std::string>(), scalar(kv.second));
  }
  if (root["grid"] && root["points"]) throw caselib::CaseError({{"grid", "", "give grid or points, not both"}});
  if (const auto g = root["grid"]) {
    if (!g.IsMap()) throw caselib::CaseError({{"grid", "", "a map of field path to a list of values"}});
    for (const auto& kv : g) {
      auto* axis = req.mutable_grid()->add_axes();
      axis->set_path(kv.first.as<std::string>());
      if (!kv.second.IsSequence())
        throw caselib::CaseError({{"grid." + axis->path(), scalar(kv.second), "a list of values, e.g. [0.1, 0.2]"}});
      for (const auto& v : kv.second) axis->add_values(scalar(v));
    }
  } else if (const auto pts = root["points"]) {
    if (!pts.IsSequence()) throw caselib::CaseError({{"points", "", "a list of maps of field path to value"}});
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!pts[i].IsMap()) throw caselib::CaseError({{"points[" + std::to_string(i) + "]", "", "a map of field path to value"}});
      auto* p = req.mutable_list()->add_points();
      for (const auto& kv : pts[i]) {
        auto* o = p->add_overrides();
        o->set_path(kv.first.as<std::string>());
        o->set_value(scalar(kv.second));
      }
    }
  }
  if (root["label"]) req.set_label(root["label"].as<std::string>());
  if (root["priority"]) req.set_priority(root["priority"].as<int>());
  if (root["device"]) req.set_device(parse_device(root["device"].as<std::string>()));
  if (root["study_error"]) req.set_study_error(root["study_error"].as<std::string>());
  if (const auto c = root["cluster"]) {
    if (!c.IsMap()) throw caselib::CaseError({{"cluster", "", "a map: partition, account, qos, time_limit"}});
    for (const auto& kv : c) {
      const auto k = kv.first.as<std::string>();
      if (!kv.second.IsScalar()) throw caselib::CaseError({{"cluster." + k, "", "a single value"}});
      const auto v = kv.second.as<std::string>();
      auto* cl = req.mutable_cluster();
      if (k == "partition") cl->set_partition(v);
      else if (k == "account") cl->set_account(v);
      else if (k == "qos") cl->set_qos(v);
      else if (k == "time_limit") cl->set_time_limit(v);
      else throw caselib::CaseError({{"cluster." + k, "", "unknown key (partition, account, qos, time_limit)"}});
    }
  }
  return req;
}

void add_vary_axes(v1::SubmitSweepRequest& req, const std::vector<std::string>& vary) {
  for (const auto& v : vary) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq + 1 >= v.size())
      throw caselib::CaseError({{"--vary", v, "takes PATH=V1,V2,..., e.g. fluid_blocks[0].velocity.x=0.1,0.2"}});
    auto* axis = req.mutable_grid()->add_axes();
    axis->set_path(v.substr(0, eq));
    std::stringstream list(v.substr(eq + 1));
    for (std::string x; std::getline(list, x, ',');)
      if (!x.empty()) axis->add_values(x);
  }
}

}  // namespace sph::cli
