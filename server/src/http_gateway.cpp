#include "sph/server/http_gateway.hpp"

#include <google/protobuf/util/json_util.h>
#include <httplib.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "sph/server/frame_encoding.hpp"
#include "sph/server/listen_address.hpp"
#include "sph/caselib/case_file.hpp"

namespace sph::server {
namespace {

using google::protobuf::Message;

// gRPC's codes as HTTP statuses (the mapping of google.rpc.Code).
int http_status(RefusalCode c) {
  switch (c) {
    case RefusalCode::kInvalidArgument: return 400;
    case RefusalCode::kNotFound: return 404;
    case RefusalCode::kResourceExhausted: return 429;
    case RefusalCode::kFailedPrecondition: return 400;
    case RefusalCode::kUnauthenticated: return 401;
    case RefusalCode::kUnavailable: return 503;
    case RefusalCode::kOutOfRange: return 400;
    case RefusalCode::kCancelled: return 499;
  }
  return 500;
}

const char* code_name(RefusalCode c) {
  switch (c) {
    case RefusalCode::kInvalidArgument: return "INVALID_ARGUMENT";
    case RefusalCode::kNotFound: return "NOT_FOUND";
    case RefusalCode::kResourceExhausted: return "RESOURCE_EXHAUSTED";
    case RefusalCode::kFailedPrecondition: return "FAILED_PRECONDITION";
    case RefusalCode::kUnauthenticated: return "UNAUTHENTICATED";
    case RefusalCode::kUnavailable: return "UNAVAILABLE";
    case RefusalCode::kOutOfRange: return "OUT_OF_RANGE";
    case RefusalCode::kCancelled: return "CANCELLED";
  }
  return "UNKNOWN";
}

// Headers on every answer, the dashboard's files included: nothing from another origin may run,
// be loaded or frame the page; no sniffing; no referrer leaves.
const httplib::Headers& default_headers() {
  static const httplib::Headers h = {
      {"Content-Security-Policy",
       "default-src 'self'; img-src 'self' data: blob:; style-src 'self'; object-src 'none'; base-uri 'none'; "
       "form-action 'self'; frame-ancestors 'none'"},
      {"X-Content-Type-Options", "nosniff"},
      {"Referrer-Policy", "no-referrer"},
      {"Cross-Origin-Opener-Policy", "same-origin"}};
  return h;
}

// An answer that holds jobs: never cached.
void secure(httplib::Response& res) { res.set_header("Cache-Control", "no-store"); }

void refuse_http(httplib::Response& res, const Refusal& r) {
  nlohmann::json j = {{"code", code_name(r.code)}, {"message", r.message}};
  if (!r.reason.empty()) j["reason"] = r.reason;
  for (const auto& [field, why] : r.violations) j["violations"].push_back({{"field", field}, {"description", why}});
  res.status = http_status(r.code);
  res.set_content(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
  secure(res);
}

std::string to_json(const Message& m) {
  std::string out;
  (void)google::protobuf::util::MessageToJsonString(m, &out);  // canonical: lowerCamelCase names
  return out;
}

void answer(httplib::Response& res, const Message& m) {
  res.status = 200;
  res.set_content(to_json(m), "application/json");
  secure(res);
}

// The body as a request message; a malformed or unknown field is INVALID_ARGUMENT, naming it.
Refused parse_body(const httplib::Request& req, Message& into) {
  const auto st = google::protobuf::util::JsonStringToMessage(req.body, &into);
  if (!st.ok())
    return bad_field("body: " + caselib::clamp_echo(std::string(st.message()), 4 * caselib::kMaxEchoedChars));
  return std::nullopt;
}

// A request whose only field is the id in the route's path (/api/v1/jobs/ID...).
template <class Request, class Response>
auto from_path_id() {
  return [](const httplib::Request& req) {
    std::pair<Request, Response> p;
    p.first.set_id(req.matches[1]);
    return p;
  };
}

// The caller the Authorization header names; else the refusal is written and false returned.
bool authenticated(JobService& service, const httplib::Request& req, httplib::Response& res, Caller& caller) {
  const bool has = req.has_header("Authorization");
  const std::string value = has ? req.get_header_value("Authorization") : "";
  if (auto r = service.authenticate(has ? &value : nullptr, caller)) {
    refuse_http(res, *r);
    return false;
  }
  return true;
}

// A number of the query (`fallback` when absent) in [lo, hi]; else INVALID_ARGUMENT naming it.
Refused query_number(const httplib::Request& req, const char* name, double lo, double hi, double fallback, double& out) {
  out = fallback;
  if (!req.has_param(name)) return std::nullopt;
  const std::string text = req.get_param_value(name);
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(out >= lo && out <= hi))
    return bad_field(std::string(name) + ": '" + caselib::clamp_echo(text, caselib::kMaxEchoedChars) + "' is not a number in [" +
                     nlohmann::json(lo).dump() + ", " + nlohmann::json(hi).dump() + "]");
  return std::nullopt;
}

void answer_frame(httplib::Response& res, std::shared_ptr<const std::string> bytes) {
  res.status = 200;
  const std::size_t size = bytes->size();
  // Sent from the shared bytes, not a copy per request.
  res.set_content_provider(size, "application/octet-stream",
                           [bytes](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             return sink.write(bytes->data() + offset, std::min(length, bytes->size() - offset));
                           });
  secure(res);
}

std::unique_ptr<httplib::Server> make_server(const std::string& tls_cert, const std::string& tls_key) {
  if (tls_cert.empty() || tls_key.empty()) return std::make_unique<httplib::Server>();
  auto s = std::make_unique<httplib::SSLServer>(tls_cert.c_str(), tls_key.c_str());
  if (!s->is_valid())
    throw std::runtime_error("tls_cert, tls_key: '" + tls_cert + "' and '" + tls_key +
                             "' are not a matching PEM certificate and key (the HTTP API cannot serve TLS)");
  return s;
}

}  // namespace

HttpGateway::HttpGateway(JobService& service, std::shared_ptr<spdlog::logger> log, const std::string& web_root,
                         const std::string& tls_cert, const std::string& tls_key)
    : service_(service), log_(std::move(log)), server_(make_server(tls_cert, tls_key)) {
  server_->new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  server_->set_payload_max_length(kMaxHttpBody);
  server_->set_default_headers(default_headers());
  routes();
  frame_routes();
  if (!web_root.empty()) {
    if (!server_->set_mount_point("/", web_root))
      throw std::runtime_error("web_root: '" + web_root + "' is not a folder (the dashboard's built files)");
    server_->set_file_extension_and_mimetype_mapping("js", "text/javascript");
    server_->set_file_extension_and_mimetype_mapping("mjs", "text/javascript");
  }
}

HttpGateway::~HttpGateway() { stop(); }

int HttpGateway::bind(const std::string& listen) {
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos) throw std::runtime_error("http_listen: '" + listen + "' is not host:port");
  std::string host = listen.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  int port = 0;
  try {
    port = std::stoi(listen.substr(colon + 1));
  } catch (const std::exception&) {
    throw std::runtime_error("http_listen: '" + listen + "' has no port number");
  }
  // SO_REUSEADDR alone: cpp-httplib's default adds SO_REUSEPORT, with which a second daemon on
  // the same port would start and share this one's clients.
  server_->set_socket_options([](socket_t s) {
    const int yes = 1;
    (void)setsockopt(s, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
  });
  const int bound = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) {
    const std::string why = why_cannot_listen(listen);
    throw std::runtime_error("http_listen: cannot serve HTTP on " + listen + ": " + (why.empty() ? "not an address" : why));
  }
  return bound;
}

void HttpGateway::start() {
  thread_ = std::thread([this] {
    server_->listen_after_bind();
    listening_ended_ = true;
  });
}

void HttpGateway::stop() {
  if (!thread_.joinable()) return;
  // cpp-httplib's stop() does nothing until the listening thread has marked the server running:
  // a stop that came first (a SIGTERM just after sphd wrote its port file, on a loaded machine)
  // would leave that thread listening and the join waiting for ever. Wait for it to run.
  while (!server_->is_running() && !listening_ended_) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  server_->stop();
  thread_.join();
}

void HttpGateway::routes() {
  // Every /api call: the caller from the Authorization header, then the service.
  auto who = [this](const httplib::Request& req, httplib::Response& res, Caller& caller) {
    return authenticated(service_, req, res, caller);
  };
  // `body`: the request message is the JSON body (submit calls); else it comes from the path.
  auto unary = [this, who](auto call, auto request_from, bool body = false) {
    return [this, who, call, request_from, body](const httplib::Request& req, httplib::Response& res) {
      Caller caller;
      if (!who(req, res, caller)) return;
      auto [request, response] = request_from(req);
      if (body) {
        if (req.body.empty()) return refuse_http(res, bad_field("body: required (the request as JSON)"));
        if (auto r = parse_body(req, request)) return refuse_http(res, *r);
      }
      if (auto r = (service_.*call)(caller, &request, &response)) return refuse_http(res, *r);
      answer(res, response);
    };
  };
  using namespace v1;
  server_->Get("/api/v1/jobs", unary(&JobService::list_jobs, [](const httplib::Request& req) {
                 std::pair<ListJobsRequest, ListJobsResponse> p;
                 for (std::size_t i = 0; i < req.get_param_value_count("states"); ++i) {
                   JobState s;
                   if (JobState_Parse(req.get_param_value("states", i), &s)) p.first.add_states(s);
                   else p.first.add_states(JobState(-1));  // refused by the service, naming the index
                 }
                 p.first.set_sweep_id(req.get_param_value("sweepId"));
                 if (req.has_param("limit")) p.first.set_limit(std::atoi(req.get_param_value("limit").c_str()));
                 return p;
               }));
  server_->Post("/api/v1/jobs", unary(
                                   &JobService::submit_case,
                                   [](const httplib::Request&) { return std::pair<SubmitCaseRequest, SubmitCaseResponse>{}; },
                                   true));
  server_->Get(R"(/api/v1/jobs/([A-Za-z0-9]+))", unary(&JobService::get_job, from_path_id<GetJobRequest, GetJobResponse>()));
  server_->Post(R"(/api/v1/jobs/([A-Za-z0-9]+):cancel)", unary(&JobService::cancel_job, from_path_id<CancelJobRequest, CancelJobResponse>()));
  server_->Post("/api/v1/sweeps", unary(
                                     &JobService::submit_sweep,
                                     [](const httplib::Request&) { return std::pair<SubmitSweepRequest, SubmitSweepResponse>{}; },
                                     true));
  server_->Get(R"(/api/v1/sweeps/([A-Za-z0-9]+))", unary(&JobService::get_sweep, from_path_id<GetSweepRequest, GetSweepResponse>()));
  // WatchJob as Server-Sent Events: `id:` is the event's sequence number, so a browser's
  // EventSource resumes by itself (Last-Event-ID); `data:` the WatchJobResponse as JSON.
  server_->Get(R"(/api/v1/jobs/([A-Za-z0-9]+)/events)", [this, who](const httplib::Request& req, httplib::Response& res) {
    Caller caller;
    if (!who(req, res, caller)) return;
    WatchJobRequest w;
    w.set_id(req.matches[1]);
    const std::string after = req.has_header("Last-Event-ID") ? req.get_header_value("Last-Event-ID")
                                                               : req.get_param_value("afterSequence");
    w.set_after_sequence(after.empty() ? 0 : std::atoll(after.c_str()));
    if (req.has_param("heartbeatS")) w.set_heartbeat_s(std::atof(req.get_param_value("heartbeatS").c_str()));
    // Refused before the stream starts (no such job, another user's): an HTTP error, not a stream.
    GetJobRequest g;
    g.set_id(w.id());
    GetJobResponse ignored;
    if (auto r = service_.get_job(caller, &g, &ignored)) return refuse_http(res, *r);
    secure(res);
    res.set_header("X-Accel-Buffering", "no");
    res.set_chunked_content_provider("text/event-stream", [this, caller, w](std::size_t, httplib::DataSink& sink) {
      auto send = [&sink](const std::string& text) { return sink.write(text.data(), text.size()); };
      const auto r = service_.watch_job(
          caller, &w,
          [&](const JobEvent& e) {
            WatchJobResponse out;
            *out.mutable_event() = e;
            return send("id: " + std::to_string(e.sequence()) + "\ndata: " + to_json(out) + "\n\n");
          },
          [&sink] { return !sink.is_writable(); });
      if (r) send("event: error\ndata: " + nlohmann::json{{"code", code_name(r->code)}, {"message", r->message}}.dump() + "\n\n");
      sink.done();
      return true;
    });
  });
  // One result file, as its bytes.
  server_->Get(R"(/api/v1/jobs/([A-Za-z0-9]+)/files/([^/]+))", [this, who](const httplib::Request& req, httplib::Response& res) {
    Caller caller;
    if (!who(req, res, caller)) return;
    FetchFileRequest f;
    f.set_job_id(req.matches[1]);
    f.set_name(req.matches[2]);
    std::string data;
    const auto r = service_.fetch_file(
        caller, &f, [&data](const FetchFileResponse& c) { return data += c.data(), true; }, [] { return false; });
    if (r) return refuse_http(res, *r);
    res.set_content(std::move(data), "application/octet-stream");
    res.set_header("Content-Disposition", "attachment; filename=\"" + f.name() + "\"");
    secure(res);
  });
  // What the dashboard must know before its first call, and nothing else: whether to ask for
  // the token (so that it never makes a call bound to be refused).
  server_->Get("/dashboard.json", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(nlohmann::json{{"tokenRequired", service_.token_required()}}.dump(), "application/json");
    secure(res);
  });
  server_->set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 413) {
      refuse_http(res, bad_field("body: larger than " + std::to_string(kMaxHttpBody) + " bytes"));
      res.status = 413;
      return;
    }
    if (res.status == 404 && res.body.empty())
      return refuse_http(res, refuse(RefusalCode::kNotFound, "NOT_FOUND", "no route " + caselib::clamp_echo(req.path, 120)));
  });
}

std::shared_ptr<const std::string> HttpGateway::encoded_live_frame(const std::string& job_id, const HeldFrame& f,
                                                                   std::size_t max_particles) {
  {
    std::lock_guard lock(encoded_mu_);
    const auto it = encoded_.find(job_id);
    if (it != encoded_.end() && it->second.sequence == f.sequence && it->second.max_particles == max_particles)
      return it->second.bytes;
  }
  auto bytes = std::make_shared<const std::string>(encode_frame(f.frame, max_particles, f.index, f.sequence));
  std::lock_guard lock(encoded_mu_);
  auto& slot = encoded_[job_id];
  if (f.sequence >= slot.sequence) slot = {f.sequence, max_particles, bytes};
  // Jobs that no poller asked about for a while are forgotten with the next job's first frame:
  // one encoding per job polled, at most kHttpThreads of them.
  if (encoded_.size() > std::size_t(kHttpThreads)) encoded_.erase(encoded_.begin());
  return bytes;
}

// Frames for the dashboard's particle view, in frame_encoding.hpp's binary layout:
//   GET jobs/ID/frames:live?afterSequence=S&maxParticles=N&waitS=W  the running job's newest
//       frame once newer than event S, waiting up to W s; 204 when none came in time or the job
//       is not running. X-Job-State says the job's state either way.
//   GET jobs/ID/frames                 an ended job's stored frames: {"times": [s, ...]}
//   GET jobs/ID/frames/K?maxParticles=N  stored frame K
void HttpGateway::frame_routes() {
  server_->Get(R"(/api/v1/jobs/([A-Za-z0-9]+)/frames:live)", [this](const httplib::Request& req, httplib::Response& res) {
    Caller caller;
    if (!authenticated(service_, req, res, caller)) return;
    double after = 0, budget = 0, wait = 0;
    for (const auto& r : {query_number(req, "afterSequence", 0, 9e18, 0, after),
                          query_number(req, "maxParticles", 0, double(kMaxFrameParticles), 0, budget),
                          query_number(req, "waitS", 0, kMaxFrameWaitS, 20, wait)})
      if (r) return refuse_http(res, *r);
    std::shared_ptr<const HeldFrame> f;
    v1::JobState state = v1::JOB_STATE_UNSPECIFIED;
    if (auto r = service_.live_frame(caller, req.matches[1], std::int64_t(after),
                                     std::chrono::milliseconds(std::int64_t(wait * 1000)), f, state))
      return refuse_http(res, *r);
    res.set_header("X-Job-State", v1::JobState_Name(state));
    if (!f) {
      res.status = 204;
      secure(res);
      return;
    }
    answer_frame(res, encoded_live_frame(req.matches[1], *f, std::size_t(budget)));
  });
  server_->Get(R"(/api/v1/jobs/([A-Za-z0-9]+)/frames)", [this](const httplib::Request& req, httplib::Response& res) {
    Caller caller;
    if (!authenticated(service_, req, res, caller)) return;
    std::vector<double> times;
    if (auto r = service_.stored_frames(caller, req.matches[1], times)) return refuse_http(res, *r);
    res.status = 200;
    res.set_content(nlohmann::json{{"times", times}}.dump(), "application/json");
    secure(res);
  });
  server_->Get(R"(/api/v1/jobs/([A-Za-z0-9]+)/frames/([0-9]{1,9}))", [this](const httplib::Request& req, httplib::Response& res) {
    Caller caller;
    if (!authenticated(service_, req, res, caller)) return;
    double budget = 0;
    if (auto r = query_number(req, "maxParticles", 0, double(kMaxFrameParticles), 0, budget)) return refuse_http(res, *r);
    const std::int64_t index = std::atoll(req.matches[2].str().c_str());
    Frame f;
    if (auto r = service_.stored_frame(caller, req.matches[1], index, f)) return refuse_http(res, *r);
    answer_frame(res, std::make_shared<const std::string>(encode_frame(f, std::size_t(budget), index, 0)));
  });
}

}  // namespace sph::server
