#include "sph/server/http_gateway.hpp"

#include <google/protobuf/util/json_util.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "sph/spec/case_file.hpp"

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

// Headers on every answer: no outside origin may run or frame anything, no sniffing, no caching
// of answers that hold jobs.
void secure(httplib::Response& res) {
  res.set_header("Content-Security-Policy", "default-src 'self'; frame-ancestors 'none'");
  res.set_header("X-Content-Type-Options", "nosniff");
  res.set_header("Cache-Control", "no-store");
}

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
    return bad_field("body: " + spec::clamp_echo(std::string(st.message()), 4 * spec::kMaxEchoedChars));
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

}  // namespace

HttpGateway::HttpGateway(JobService& service, std::shared_ptr<spdlog::logger> log)
    : service_(service), log_(std::move(log)), server_(std::make_unique<httplib::Server>()) {
  server_->new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  server_->set_payload_max_length(kMaxHttpBody);
  routes();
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
  const int bound = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) throw std::runtime_error("http_listen: cannot listen on " + listen + " (in use, or not an address)");
  return bound;
}

void HttpGateway::start() {
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

void HttpGateway::stop() {
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

void HttpGateway::routes() {
  // Every /api call: the caller from the Authorization header, then the service.
  auto who = [this](const httplib::Request& req, httplib::Response& res, Caller& caller) {
    const bool has = req.has_header("Authorization");
    const std::string value = has ? req.get_header_value("Authorization") : "";
    if (auto r = service_.authenticate(has ? &value : nullptr, caller)) {
      refuse_http(res, *r);
      return false;
    }
    return true;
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
  server_->set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 413) {
      refuse_http(res, bad_field("body: larger than " + std::to_string(kMaxHttpBody) + " bytes"));
      res.status = 413;
      return;
    }
    if (res.status == 404 && res.body.empty())
      return refuse_http(res, refuse(RefusalCode::kNotFound, "NOT_FOUND", "no route " + spec::clamp_echo(req.path, 120)));
  });
}

}  // namespace sph::server
