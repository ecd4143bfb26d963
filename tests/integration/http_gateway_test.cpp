// The HTTP gateway as a browser or curl meets it: a real sphd with a token, its JSON API on
// 127.0.0.1. Without the token every call is 401; with it a case is submitted, its events
// stream as Server-Sent Events to the final one (and resume after an id), a file comes as its
// bytes; malformed JSON, an unknown field, an oversized body, unknown ids and routes and a
// path trick each get their HTTP error with the gRPC code in a JSON body, and the daemon stays up.
#include <gtest/gtest.h>
#include <google/protobuf/util/json_util.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "daemon_process.hpp"
#include "sphd_client.hpp"

namespace sph::test {
namespace {

const char* kToken = "http-token-0123456789";

struct Gateway {
  DaemonProcess daemon;
  httplib::Client client;
  static std::vector<std::string> args(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir.parent_path());
    const auto tokens = dir.string() + ".tokens";
    std::ofstream(tokens) << kToken << " alice\n";
    std::filesystem::permissions(tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                                 std::filesystem::perm_options::replace);
    return {"--cpu-threads", "1", "--token-file", tokens, "--http-listen", "127.0.0.1:0",
            "--http-port-file", (dir.parent_path() / (dir.filename().string() + ".http_port")).string(),
            "--progress-interval", "0.05"};
  }
  static int port(const std::filesystem::path& dir) {
    return std::stoi(slurp(dir.parent_path() / (dir.filename().string() + ".http_port")));
  }
  explicit Gateway(const std::filesystem::path& dir) : daemon(dir, args(dir)), client("127.0.0.1", port(dir)) {
    client.set_read_timeout(120, 0);
  }
  httplib::Headers auth() const { return {{"Authorization", std::string("Bearer ") + kToken}}; }
};

std::string submit_body(double end_time) {
  v1::SubmitCaseRequest req;
  *req.mutable_spec() = demo(end_time);
  req.set_device(v1::DEVICE_CPU);
  std::string body;
  (void)google::protobuf::util::MessageToJsonString(req, &body);
  return body;
}

TEST(HttpGateway, NoTokenNoData) {
  Gateway g(work_dir("http_no_token"));
  for (const char* path : {"/api/v1/jobs", "/api/v1/jobs/j0000000000", "/api/v1/jobs/j0000000000/events"}) {
    const auto r = g.client.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 401) << path;
    EXPECT_EQ(nlohmann::json::parse(r->body)["code"], "UNAUTHENTICATED");
    EXPECT_EQ(r->get_header_value("Content-Security-Policy"), "default-src 'self'; frame-ancestors 'none'");
    EXPECT_FALSE(r->has_header("Set-Cookie"));
  }
  const auto r = g.client.Post("/api/v1/jobs", submit_body(0.02), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
}

TEST(HttpGateway, SubmitStreamFetchAsABrowserWould) {
  Gateway g(work_dir("http_submit"));
  const auto posted = g.client.Post("/api/v1/jobs", g.auth(), submit_body(0.1), "application/json");
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 200) << posted->body;
  const auto job = nlohmann::json::parse(posted->body)["job"];
  const std::string id = job["id"];
  EXPECT_EQ(job["state"], "JOB_STATE_QUEUED");
  EXPECT_EQ(job["owner"], "alice");
  // The events, as Server-Sent Events, to the final one.
  std::string stream;
  const auto events = g.client.Get(("/api/v1/jobs/" + id + "/events").c_str(), g.auth(),
                                   [&](const char* data, std::size_t n) { return stream.append(data, n), true; });
  ASSERT_TRUE(events);
  EXPECT_EQ(events->status, 200);
  EXPECT_EQ(events->get_header_value("Content-Type"), "text/event-stream");
  std::vector<nlohmann::json> parsed;
  std::vector<long> ids;
  std::istringstream lines(stream);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("id: ", 0) == 0) ids.push_back(std::stol(line.substr(4)));
    if (line.rfind("data: ", 0) == 0) parsed.push_back(nlohmann::json::parse(line.substr(6))["event"]);
  }
  ASSERT_GE(parsed.size(), 3u) << stream.substr(0, 500);
  EXPECT_TRUE(parsed.front().contains("status"));
  ASSERT_TRUE(parsed.back().contains("finished")) << parsed.back().dump();
  EXPECT_EQ(parsed.back()["finished"]["state"], "JOB_STATE_COMPLETED");
  // Resumed after an event id (a browser's EventSource sends Last-Event-ID), it starts after it.
  const long k = ids[ids.size() / 2];
  auto headers = g.auth();
  headers.emplace("Last-Event-ID", std::to_string(k));
  const auto resumed = g.client.Get(("/api/v1/jobs/" + id + "/events").c_str(), headers);
  ASSERT_TRUE(resumed);
  std::istringstream again(resumed->body);
  for (std::string line; std::getline(again, line);)
    if (line.rfind("id: ", 0) == 0) EXPECT_GE(std::stol(line.substr(4)), k);
  // The job, the list, and a file's bytes.
  const auto got = g.client.Get(("/api/v1/jobs/" + id).c_str(), g.auth());
  ASSERT_TRUE(got && got->status == 200);
  EXPECT_EQ(nlohmann::json::parse(got->body)["job"]["state"], "JOB_STATE_COMPLETED");
  const auto listed = g.client.Get("/api/v1/jobs?states=JOB_STATE_COMPLETED&limit=5", g.auth());
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_EQ(nlohmann::json::parse(listed->body)["jobs"].size(), 1u);
  const auto summary = g.client.Get(("/api/v1/jobs/" + id + "/files/summary.json").c_str(), g.auth());
  ASSERT_TRUE(summary && summary->status == 200);
  EXPECT_EQ(nlohmann::json::parse(summary->body)["status"], "completed");
}

TEST(HttpGateway, BadRequestsGetTheirErrorAndTheDaemonStaysUp) {
  Gateway g(work_dir("http_bad"));
  auto post = [&](const std::string& body) { return g.client.Post("/api/v1/jobs", g.auth(), body, "application/json"); };
  auto expect = [](const httplib::Result& r, int status, const std::string& code, const std::string& what) {
    ASSERT_TRUE(r) << what;
    EXPECT_EQ(r->status, status) << what << ": " << r->body;
    EXPECT_EQ(nlohmann::json::parse(r->body)["code"], code) << what;
  };
  expect(post("{not json"), 400, "INVALID_ARGUMENT", "malformed JSON");
  expect(post("{\"spek\": {}}"), 400, "INVALID_ARGUMENT", "an unknown field");
  expect(post(""), 400, "INVALID_ARGUMENT", "no body");
  {
    auto c = demo(0.02);
    c.set_particle_spacing(-1);
    v1::SubmitCaseRequest req;
    *req.mutable_spec() = c;
    std::string body;
    (void)google::protobuf::util::MessageToJsonString(req, &body);
    const auto r = post(body);
    expect(r, 400, "INVALID_ARGUMENT", "a bad case");
    EXPECT_EQ(nlohmann::json::parse(r->body)["violations"][0]["field"], "particle_spacing");
  }
  expect(post(std::string(9u << 20, ' ')), 413, "INVALID_ARGUMENT", "a 9 MiB body");
  expect(g.client.Get("/api/v1/jobs/j0000000000", g.auth()), 404, "NOT_FOUND", "an unknown job");
  expect(g.client.Get("/api/v1/jobs/j0000000000/events", g.auth()), 404, "NOT_FOUND", "events of an unknown job");
  expect(g.client.Get("/api/v1/nothing", g.auth()), 404, "NOT_FOUND", "an unknown route");
  expect(g.client.Get("/api/v1/jobs?states=SLEEPING", g.auth()), 400, "INVALID_ARGUMENT", "an unknown state");
  const auto posted = post(submit_body(0.02));
  ASSERT_TRUE(posted && posted->status == 200);
  const std::string id = nlohmann::json::parse(posted->body)["job"]["id"];
  expect(g.client.Get(("/api/v1/jobs/" + id + "/files/..%2F..%2Fjobs.db").c_str(), g.auth()), 404, "NOT_FOUND",
         "a path trick");
  // A watcher that goes away mid-stream costs the run nothing: the job still completes.
  int chunks = 0;
  (void)g.client.Get(("/api/v1/jobs/" + id + "/events").c_str(), g.auth(),
                     [&](const char*, std::size_t) { return ++chunks < 2; });
  std::string state;
  for (int i = 0; i < 1200 && state != "JOB_STATE_COMPLETED" && state != "JOB_STATE_FAILED"; ++i) {
    const auto r = g.client.Get(("/api/v1/jobs/" + id).c_str(), g.auth());
    ASSERT_TRUE(r && r->status == 200);
    state = nlohmann::json::parse(r->body)["job"]["state"];
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_EQ(state, "JOB_STATE_COMPLETED");
  EXPECT_TRUE(g.daemon.running());
}

}  // namespace
}  // namespace sph::test
