// The HTTP gateway as a browser or curl meets it: a real sphd with a token, its JSON API on
// 127.0.0.1. Without the token every call is 401; with it a case is submitted, its events
// stream as Server-Sent Events to the final one (and resume after an id), a file comes as its
// bytes, frames in their binary layout (live, then stored), a case file's text is parsed and
// checked without queueing; malformed JSON, an unknown field, an oversized body, unknown ids and
// routes, bad query numbers and a path trick each get their HTTP error with the gRPC code in a
// JSON body, and the daemon stays up. The dashboard's files load without the token.
#include <gtest/gtest.h>

#include <algorithm>
#include <google/protobuf/util/json_util.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include <cstring>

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
  for (const char* path : {"/api/v1/jobs", "/api/v1/jobs/j0000000000", "/api/v1/jobs/j0000000000/events",
                           "/api/v1/jobs/j0000000000/frames:live", "/api/v1/jobs/j0000000000/frames",
                           "/api/v1/jobs/j0000000000/frames/0", "/api/v1/sweeps/s0000000000"}) {
    const auto r = g.client.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 401) << path;
    EXPECT_EQ(nlohmann::json::parse(r->body)["code"], "UNAUTHENTICATED");
    const auto csp = r->get_header_value("Content-Security-Policy");
    EXPECT_NE(csp.find("default-src 'self'"), std::string::npos) << csp;
    EXPECT_NE(csp.find("frame-ancestors 'none'"), std::string::npos) << csp;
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

struct FrameHeader {
  std::string magic;
  std::uint32_t version = 0, n = 0, total = 0, flags = 0;
  double time = 0;
  std::int64_t index = 0, sequence = 0;
};

FrameHeader frame_header(const std::string& body) {
  FrameHeader h;
  if (body.size() < 48) return h;
  h.magic = body.substr(0, 4);
  std::memcpy(&h.version, body.data() + 4, 4);
  std::memcpy(&h.n, body.data() + 8, 4);
  std::memcpy(&h.total, body.data() + 12, 4);
  std::memcpy(&h.time, body.data() + 16, 8);
  std::memcpy(&h.index, body.data() + 24, 8);
  std::memcpy(&h.sequence, body.data() + 32, 8);
  std::memcpy(&h.flags, body.data() + 40, 4);
  return h;
}

TEST(HttpGateway, FramesComeAsBinaryLiveThenStored) {
  Gateway g(work_dir("http_frames"));
  const auto posted = g.client.Post("/api/v1/jobs", g.auth(), submit_body(0.3), "application/json");
  ASSERT_TRUE(posted && posted->status == 200);
  const std::string id = nlohmann::json::parse(posted->body)["job"]["id"];
  const std::string live = "/api/v1/jobs/" + id + "/frames:live";
  // While it runs: the newest frame, whole or subsampled, each poll newer than the one before.
  std::int64_t after = 0;
  int seen = 0;
  std::string state = "JOB_STATE_QUEUED";
  for (int i = 0; i < 600 && seen < 2 && state != "JOB_STATE_COMPLETED"; ++i) {
    const auto r = g.client.Get((live + "?maxParticles=100&waitS=5&afterSequence=" + std::to_string(after)).c_str(), g.auth());
    ASSERT_TRUE(r);
    state = r->get_header_value("X-Job-State");
    if (r->status == 204) continue;
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/octet-stream");
    const auto h = frame_header(r->body);
    EXPECT_EQ(h.magic, "SPHF");
    EXPECT_EQ(h.version, 1u);
    EXPECT_LE(h.n, 100u);
    EXPECT_GT(h.total, 1000u) << "the demo's dam break holds thousands";
    EXPECT_GT(h.sequence, after);
    EXPECT_EQ(r->body.size(), 48 + 24 * std::size_t(h.n) + (h.n + 3) / 4 * 4) << "the layout of frame_encoding.hpp";
    after = h.sequence;
    ++seen;
  }
  EXPECT_GE(seen, 1) << "no live frame while the job ran";
  for (int i = 0; i < 1200 && state != "JOB_STATE_COMPLETED"; ++i) {
    const auto r = g.client.Get(("/api/v1/jobs/" + id).c_str(), g.auth());
    ASSERT_TRUE(r && r->status == 200);
    state = nlohmann::json::parse(r->body)["job"]["state"];
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_EQ(state, "JOB_STATE_COMPLETED");
  // Ended: no live frame (204, saying why), the stored ones by number.
  const auto ended = g.client.Get((live + "?waitS=0").c_str(), g.auth());
  ASSERT_TRUE(ended);
  EXPECT_EQ(ended->status, 204);
  EXPECT_EQ(ended->get_header_value("X-Job-State"), "JOB_STATE_COMPLETED");
  const auto times = g.client.Get(("/api/v1/jobs/" + id + "/frames").c_str(), g.auth());
  ASSERT_TRUE(times && times->status == 200) << (times ? times->body : "");
  const auto t = nlohmann::json::parse(times->body)["times"];
  ASSERT_EQ(t.size(), 7u) << "0.3 s at a frame every 0.05 s, and the first";
  EXPECT_DOUBLE_EQ(t[0].get<double>(), 0.0);
  const auto last = g.client.Get(("/api/v1/jobs/" + id + "/frames/6").c_str(), g.auth());
  ASSERT_TRUE(last && last->status == 200);
  const auto h = frame_header(last->body);
  EXPECT_EQ(h.n, h.total) << "no maxParticles: every particle";
  EXPECT_EQ(h.index, 6);
  EXPECT_NEAR(h.time, 0.3, 1e-9);
  auto expect = [&](const std::string& path, int status, const std::string& code) {
    const auto r = g.client.Get(path.c_str(), g.auth());
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, status) << path << ": " << r->body;
    EXPECT_EQ(nlohmann::json::parse(r->body)["code"], code) << path;
  };
  expect("/api/v1/jobs/" + id + "/frames/7", 400, "OUT_OF_RANGE");
  expect("/api/v1/jobs/" + id + "/frames/0?maxParticles=-3", 400, "INVALID_ARGUMENT");
  expect(live + "?waitS=abc", 400, "INVALID_ARGUMENT");
  expect(live + "?waitS=3600", 400, "INVALID_ARGUMENT");
  expect("/api/v1/jobs/j0000000000/frames/0", 404, "NOT_FOUND");
  expect("/api/v1/jobs/j0000000000/frames:live", 404, "NOT_FOUND");
  EXPECT_TRUE(g.daemon.running());
}

TEST(HttpGateway, ACaseFileTextIsParsedAndCheckedWithoutQueueing) {
  Gateway g(work_dir("http_case_text"));
  const std::string text = slurp(std::filesystem::path(SPH_CASES_DIR) / "demo.yaml");
  auto post = [&](const nlohmann::json& body) { return g.client.Post("/api/v1/jobs", g.auth(), body.dump(), "application/json"); };
  // A bad field is named with its line and column in the text.
  std::string bad = text;
  bad.replace(bad.find("particle_spacing: 0.02"), 22, "particle_spacing: -0.02");
  auto r = post({{"caseText", bad}, {"validateOnly", true}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  const auto refusal = nlohmann::json::parse(r->body);
  EXPECT_EQ(refusal["violations"][0]["field"], "particle_spacing");
  const auto line = 1 + std::count(bad.begin(), bad.begin() + std::ptrdiff_t(bad.find("particle_spacing: -0.02")), '\n');
  EXPECT_NE(refusal["message"].get<std::string>().find("line " + std::to_string(line) + ", column 1:"), std::string::npos)
      << refusal["message"];
  // An override is checked too.
  r = post({{"caseText", text}, {"overrides", {{{"path", "time.end_time"}, {"value", "-1"}}}}, {"validateOnly", true}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400) << r->body;
  // Valid: the answer names the case and nothing is queued.
  r = post({{"caseText", text}, {"overrides", {{{"path", "time.end_time"}, {"value", "0.02"}}}}, {"validateOnly", true}});
  ASSERT_TRUE(r && r->status == 200) << (r ? r->body : "");
  EXPECT_EQ(nlohmann::json::parse(r->body)["job"]["name"], "demo_dam_break");
  EXPECT_FALSE(nlohmann::json::parse(r->body)["job"].contains("id"));
  const auto listed = g.client.Get("/api/v1/jobs", g.auth());
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_FALSE(nlohmann::json::parse(listed->body).contains("jobs")) << listed->body;
  // Both a spec and a text: refused, naming them.
  r = post({{"caseText", text}, {"spec", {{"name", "x"}}}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  // Queued for real, with its override applied.
  r = post({{"caseText", text}, {"overrides", {{{"path", "time.end_time"}, {"value", "0.02"}}}}, {"device", "DEVICE_CPU"}});
  ASSERT_TRUE(r && r->status == 200) << (r ? r->body : "");
  EXPECT_EQ(nlohmann::json::parse(r->body)["job"]["state"], "JOB_STATE_QUEUED");
}

TEST(HttpGateway, SweepsCancelAndTheLiveRecordOfARunningJob) {
  Gateway g(work_dir("http_sweeps"));
  auto post = [&](const std::string& path, const std::string& body) { return g.client.Post(path.c_str(), g.auth(), body, "application/json"); };
  // A long job runs; a sweep of two points queues behind it.
  const auto long_job = post("/api/v1/jobs", submit_body(30));
  ASSERT_TRUE(long_job && long_job->status == 200);
  const std::string running = nlohmann::json::parse(long_job->body)["job"]["id"];
  v1::SubmitSweepRequest sw;
  *sw.mutable_base() = demo(0.02);
  auto* axis = sw.mutable_grid()->add_axes();
  axis->set_path("particle_spacing");
  axis->add_values("0.04");
  axis->add_values("0.05");
  std::string body;
  (void)google::protobuf::util::MessageToJsonString(sw, &body);
  const auto swept = post("/api/v1/sweeps", body);
  ASSERT_TRUE(swept && swept->status == 200) << (swept ? swept->body : "");
  const auto sweep = nlohmann::json::parse(swept->body)["sweep"];
  const std::string sweep_id = sweep["id"];
  ASSERT_EQ(sweep["jobIds"].size(), 2u);
  EXPECT_EQ(sweep["axes"][0]["path"], "particle_spacing");
  EXPECT_EQ(sweep["axes"][0]["label"], "particle spacing (m)");
  const auto got = g.client.Get(("/api/v1/sweeps/" + sweep_id).c_str(), g.auth());
  ASSERT_TRUE(got && got->status == 200);
  EXPECT_EQ(nlohmann::json::parse(got->body)["sweep"]["total"], 2);
  const auto listed = g.client.Get(("/api/v1/jobs?sweepId=" + sweep_id).c_str(), g.auth());
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_EQ(nlohmann::json::parse(listed->body)["jobs"].size(), 2u);
  // The running job's record carries its device and newest progress.
  nlohmann::json job;
  for (int i = 0; i < 600; ++i) {
    const auto r = g.client.Get(("/api/v1/jobs/" + running).c_str(), g.auth());
    ASSERT_TRUE(r && r->status == 200);
    job = nlohmann::json::parse(r->body)["job"];
    if (job.contains("live")) break;
    std::this_thread::sleep_for(50ms);
  }
  EXPECT_EQ(job["state"], "JOB_STATE_RUNNING");
  EXPECT_EQ(job["device"], "cpu");
  ASSERT_TRUE(job.contains("live")) << job.dump();
  EXPECT_GT(std::stol(job["live"]["particles"].get<std::string>()), 1000) << "int64 as a string, in the JSON mapping";
  EXPECT_GT(job["live"]["particleStepsPerS"].get<double>(), 0);
  // Cancel: a queued point, then the running job; a second cancel is FAILED_PRECONDITION.
  const std::string queued = sweep["jobIds"][0];
  const auto c1 = post("/api/v1/jobs/" + queued + ":cancel", "");
  ASSERT_TRUE(c1 && c1->status == 200) << (c1 ? c1->body : "");
  EXPECT_EQ(nlohmann::json::parse(c1->body)["job"]["state"], "JOB_STATE_CANCELLED");
  const auto again = post("/api/v1/jobs/" + queued + ":cancel", "");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 400);
  EXPECT_EQ(nlohmann::json::parse(again->body)["code"], "FAILED_PRECONDITION");
  const auto c2 = post("/api/v1/jobs/" + running + ":cancel", "");
  ASSERT_TRUE(c2 && c2->status == 200);
  EXPECT_EQ(nlohmann::json::parse(c2->body)["job"]["state"], "JOB_STATE_CANCELLED");
  const auto unknown = post("/api/v1/jobs/j0000000000:cancel", "");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
}

TEST(HttpGateway, TheDashboardLoadsWithoutTheTokenAndTellsItIsNeeded) {
  Gateway g(work_dir("http_dashboard"));
  const auto config = g.client.Get("/dashboard.json");
  ASSERT_TRUE(config && config->status == 200);
  EXPECT_EQ(nlohmann::json::parse(config->body), nlohmann::json({{"tokenRequired", true}}));
  const auto index = g.client.Get("/");
  ASSERT_TRUE(index);
  ASSERT_EQ(index->status, 200) << "the dashboard is built with sphd (web/)";
  EXPECT_NE(index->body.find("sphd dashboard"), std::string::npos);
  EXPECT_NE(index->get_header_value("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  const auto app = g.client.Get("/app.js");
  ASSERT_TRUE(app && app->status == 200);
  EXPECT_EQ(app->get_header_value("Content-Type"), "text/javascript");
  const auto missing = g.client.Get("/no-such-file.js");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  const auto trick = g.client.Get("/../jobs.db");
  ASSERT_TRUE(trick);
  EXPECT_NE(trick->status, 200);
}

}  // namespace
}  // namespace sph::test
