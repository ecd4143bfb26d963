// sphd against a hostile or careless client: every request that once crashed the daemon, ran it
// out of memory or hung a watch, sent to a real daemon under an address-space limit (so that an
// unbounded allocation fails the test, not the machine). Each must be refused with its status
// code and the field it is about, and the daemon must keep serving. Then named clients: two
// users and an admin, each seeing what they may. Then the windows a kill -9 can leave: a job
// recorded as ended whose final event was never written, a job folder removed, SIGHUP mid-run.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <map>
#include <set>
#include <random>
#include <regex>
#include <sys/wait.h>

#include "daemon_process.hpp"
#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"
#include "sphd_client.hpp"

namespace sph::test {
namespace {

constexpr rlim_t kAddressSpace = rlim_t(6) << 30;  // 6 GiB: gRPC's threads and arenas, with room

grpc::Status submit_sweep(v1::SimulationService::Stub& stub, const v1::SubmitSweepRequest& req, v1::Sweep* out = nullptr) {
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 60s);
  v1::SubmitSweepResponse resp;
  const auto s = stub.SubmitSweep(&ctx, req, &resp);
  if (out) *out = resp.sweep();
  return s;
}

v1::SubmitSweepRequest one_axis(const std::string& path, const std::vector<std::string>& values) {
  v1::SubmitSweepRequest req;
  *req.mutable_base() = demo(0.02);
  req.set_device(v1::DEVICE_CPU);
  auto* axis = req.mutable_grid()->add_axes();
  axis->set_path(path);
  for (const auto& v : values) axis->add_values(v);
  return req;
}

long peak_rss_kib(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

std::string billion_laughs() {
  std::string t = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char k = 'b'; k <= 'j'; ++k) {
    t += std::string(1, k) + ": &" + k + " [";
    for (int i = 0; i < 10; ++i) t += std::string(i ? ", " : "") + "*" + char(k - 1);
    t += "]\n";
  }
  return t;  // 1 KB naming 10^9 values
}

void expect_code(const grpc::Status& s, grpc::StatusCode code, const std::string& names, const std::string& what) {
  EXPECT_EQ(s.error_code(), code) << what << ": " << s.error_message();
  if (!names.empty()) EXPECT_NE(s.error_message().find(names), std::string::npos) << what << ": " << s.error_message();
  EXPECT_LT(s.error_message().size(), 8000u) << what << ": the reply stays small";
  EXPECT_EQ(s.error_message().find("-9223372036854775808"), std::string::npos) << what << ": " << s.error_message();
}

TEST(SphdHostile, EveryKnownCrashIsRefusedAndTheDaemonKeepsServing) {
  DaemonProcess d(work_dir("hostile"), {"--cpu-threads", "1", "--max-queued", "1000"}, kAddressSpace);
  auto stub = d.stub();
  int tried = 0;
  auto check = [&](const grpc::Status& s, grpc::StatusCode code, const std::string& names, const std::string& what) {
    ++tried;
    expect_code(s, code, names, what);
    ASSERT_TRUE(d.running()) << "sphd died on: " << what;
  };
  using C = grpc::StatusCode;
  // Overrides.
  for (const char* p : {"fluid_blocks[-1]", "fluid_blocks[-1].velocity.x", "fluid_blocks[-2].velocity.x",
                        "fluid_blocks[300000000].velocity.x"})
    check(submit_sweep(*stub, one_axis(p, {"1"})), C::INVALID_ARGUMENT, p, p);
  std::string deep;
  for (int i = 0; i < 1'000'000; ++i) deep += "a.";
  check(submit_sweep(*stub, one_axis(deep + "b", {"1"})), C::INVALID_ARGUMENT, "path", "a path of a million steps");
  const std::string laughs = billion_laughs();
  check(submit_sweep(*stub, one_axis("name", {laughs})), C::INVALID_ARGUMENT, "expands", "billion laughs in an override");
  check(submit_sweep(*stub, one_axis("time.end_time", {"&x [*x]"})), C::INVALID_ARGUMENT, "", "a recursive alias");
  {
    auto req = one_axis("time.end_time", std::vector<std::string>(1000, "0.01"));
    auto* b = req.mutable_grid()->add_axes();
    b->set_path("time.output_interval");
    for (int i = 0; i < 20000; ++i) b->add_values("0.01");
    const auto t0 = std::chrono::steady_clock::now();
    check(submit_sweep(*stub, req), C::RESOURCE_EXHAUSTED, "20000000 points", "a 1000 x 20000 grid");
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s) << "refused before the grid is built";
  }
  // Cases larger than their fluid blocks say.
  {
    auto c = demo(0.02);
    c.set_particle_spacing(1e-4);
    c.clear_containers();
    c.mutable_fluid_blocks(0)->mutable_box()->mutable_max()->set_x(0.01);
    c.mutable_fluid_blocks(0)->mutable_box()->mutable_max()->set_y(0.01);
    auto* w = c.add_walls()->mutable_box();
    w->mutable_min()->set_x(-100), w->mutable_min()->set_y(-100), w->mutable_max()->set_x(100), w->mutable_max()->set_y(-99);
    grpc::Status s;
    submit(*stub, c, &s);
    check(s, C::RESOURCE_EXHAUSTED, "particles", "a 200 m wall at dp 1e-4");
  }
  {
    auto c = demo(0.02);
    auto* in = c.mutable_containers(0)->mutable_inner();
    in->mutable_max()->set_x(1e5), in->mutable_max()->set_y(1e5);
    grpc::Status s;
    submit(*stub, c, &s);
    check(s, C::RESOURCE_EXHAUSTED, "", "a 1e5 m tank");
  }
  {
    auto c = demo(0.02);
    c.set_dimensions(3);
    c.set_particle_spacing(1e-9);
    for (auto& b : *c.mutable_fluid_blocks()) b.mutable_box()->mutable_max()->set_z(0.1);
    for (auto& t : *c.mutable_containers()) t.mutable_inner()->mutable_max()->set_z(0.1);
    grpc::Status s;
    submit(*stub, c, &s);
    EXPECT_TRUE(s.error_code() == C::RESOURCE_EXHAUSTED || s.error_code() == C::INVALID_ARGUMENT) << s.error_message();
    check(s, s.error_code(), "", "3D at dp 1e-9");
  }
  // Cases that cannot finish.
  {
    auto c = demo(0.02);
    c.mutable_time()->set_fixed_dt(1e-300);
    grpc::Status s;
    submit(*stub, c, &s);
    check(s, C::INVALID_ARGUMENT, "time.fixed_dt", "fixed_dt 1e-300");
    c = demo(0.02);
    c.mutable_time()->set_end_time(1e30);
    c.mutable_time()->set_output_interval(1e26);
    submit(*stub, c, &s);
    check(s, C::INVALID_ARGUMENT, "time.end_time", "end_time 1e30");
    c = demo(0.02);
    auto* dom = c.mutable_domain()->mutable_box();
    dom->mutable_min()->set_x(-5e6), dom->mutable_min()->set_y(-5e6), dom->mutable_max()->set_x(5e6), dom->mutable_max()->set_y(5e6);
    submit(*stub, c, &s);
    check(s, C::RESOURCE_EXHAUSTED, "cells", "a 1e7 m domain");
    c = demo(0.02);
    for (int i = 0; i < 20000; ++i) *c.add_fluid_blocks() = c.fluid_blocks(0);
    const auto t0 = std::chrono::steady_clock::now();
    submit(*stub, c, &s);
    check(s, C::INVALID_ARGUMENT, "fluid_blocks", "20,000 fluid blocks");
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  }
  // Unbounded fields.
  {
    grpc::ClientContext ctx;
    v1::SubmitCaseRequest req;
    *req.mutable_spec() = demo(0.02);
    req.set_label(std::string(100'000, 'l'));
    v1::SubmitCaseResponse j;
    check(stub->SubmitCase(&ctx, req, &j), C::INVALID_ARGUMENT, "label", "a 100 KB label");
    auto c = demo(0.02);
    c.set_name(std::string(1 << 20, 'n'));
    grpc::Status s;
    submit(*stub, c, &s);
    check(s, C::INVALID_ARGUMENT, "name", "a 1 MiB name");
    c = demo(0.02);
    c.set_name("..");
    submit(*stub, c, &s);
    check(s, C::INVALID_ARGUMENT, "name", "the name '..'");
  }
  // Status codes.
  {
    grpc::ClientContext ctx;
    v1::ListJobsRequest req;
    req.add_states(v1::JobState(99));
    v1::ListJobsResponse resp;
    check(stub->ListJobs(&ctx, req, &resp), C::INVALID_ARGUMENT, "states[0]", "ListJobs(states=[99])");
  }
  {
    const v1::Job j = submit(*stub, demo(0.02));
    wait_for(*stub, j.id(), [](const v1::Job& x) { return ended(x.state()); });
    std::string served;
    check(fetch_file(*stub, j.id(), "../../jobs.db", &served), C::NOT_FOUND, "", "fetch ../../jobs.db");
    EXPECT_TRUE(served.empty()) << "a file outside the job's folder was served";
  }
  // A bounded fuzz of overrides (fixed seed): random paths and values through SubmitSweep.
  std::mt19937 rng(20261217);
  const std::string path_chars = "abfluid_blocks.[]0123456789-x";
  const std::vector<std::string> values = {"1", "-1", "1e308", "[1, 2]", "{a: 1}", "*x", "&a [*a]", "'", "[[[[[[", "null", ""};
  int fuzzed = 0;
  for (int i = 0; i < 300; ++i) {
    std::string p;
    const int len = 1 + int(rng() % 40);
    for (int k = 0; k < len; ++k) p += path_chars[rng() % path_chars.size()];
    if (rng() % 3 == 0) p = "fluid_blocks[" + std::to_string(int(rng() % 7) - 3) + "]." + p;
    v1::SubmitSweepRequest req;
    *req.mutable_base() = demo(0.02);
    req.set_device(v1::DEVICE_CPU);
    auto* o = req.mutable_list()->add_points()->add_overrides();
    o->set_path(p);
    o->set_value(values[rng() % values.size()]);
    v1::Sweep sw;
    const auto s = submit_sweep(*stub, req, &sw);
    ++fuzzed;
    EXPECT_TRUE(s.ok() || s.error_code() == C::INVALID_ARGUMENT || s.error_code() == C::RESOURCE_EXHAUSTED)
        << p << ": " << s.error_message();
    ASSERT_TRUE(d.running()) << "sphd died on the override " << p << " = " << o->value();
    for (const auto& id : sw.job_ids()) (void)cancel(*stub, id);  // a valid random override need not run
  }
  // Still serving, a valid case still runs, and the daemon stayed small.
  const v1::Job ok = submit(*stub, demo(0.02));
  EXPECT_EQ(wait_for(*stub, ok.id(), [](const v1::Job& j) { return ended(j.state()); }).state(), v1::JOB_STATE_COMPLETED);
  const long rss = peak_rss_kib(d.pid());
  EXPECT_GT(rss, 0);
  EXPECT_LT(rss, 1'500'000) << "peak RSS " << rss << " KiB";
  std::printf("hostile requests: %d named, %d fuzzed overrides; crashes 0; peak RSS %ld KiB\n", tried, fuzzed, rss);
}

// A refusal carries google.rpc details a client reads without parsing text: BadRequest with
// every bad field for INVALID_ARGUMENT, ErrorInfo with a reason otherwise.
TEST(SphdHostile, RefusalsCarryStructuredDetails) {
  DaemonProcess d(work_dir("details"), {"--cpu-threads", "1", "--max-queued", "1"});
  auto stub = d.stub();
  auto c = demo(0.02);
  c.set_particle_spacing(-1);
  c.mutable_fluid()->set_density(0);
  grpc::Status s;
  submit(*stub, c, &s);
  ASSERT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  google::rpc::Status details;
  ASSERT_TRUE(details.ParseFromString(s.error_details()));
  ASSERT_EQ(details.details_size(), 1);
  google::rpc::BadRequest bad;
  ASSERT_TRUE(details.details(0).UnpackTo(&bad));
  std::set<std::string> fields;
  for (const auto& v : bad.field_violations()) fields.insert(v.field());
  EXPECT_TRUE(fields.count("particle_spacing")) << bad.DebugString();
  EXPECT_TRUE(fields.count("fluid.density")) << bad.DebugString();
  // The queue of one is full once a job waits in it.
  submit(*stub, demo(20));
  submit(*stub, demo(20), &s);
  ASSERT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  ASSERT_TRUE(details.ParseFromString(s.error_details()));
  google::rpc::ErrorInfo info;
  ASSERT_TRUE(details.details(0).UnpackTo(&info));
  EXPECT_EQ(info.reason(), "QUEUE_FULL");
  EXPECT_EQ(info.domain(), "sph.v1");
}

// Two users and an admin from one token file: a user sees and cancels only their own jobs.
TEST(SphdHostile, NamedClientsSeeOnlyTheirOwnJobs) {
  const auto dir = work_dir("users");
  std::filesystem::create_directories(dir.parent_path());
  const auto tokens = dir.string() + ".tokens";
  std::ofstream(tokens) << "# token user role\n"
                           "alice-0123456789abcdef alice\n"
                           "bob-0123456789abcdef-x bob user\n"
                           "root-0123456789abcdef0 ops admin\n";
  // Readable by others: refused at start, naming the file.
  std::filesystem::permissions(tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                           std::filesystem::perms::group_read, std::filesystem::perm_options::replace);
  EXPECT_THROW(DaemonProcess(work_dir("users_open"), {"--token-file", tokens}), std::runtime_error);
  std::filesystem::permissions(tokens, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::replace);
  DaemonProcess d(dir, {"--cpu-threads", "1", "--token-file", tokens});
  auto stub = d.stub();
  grpc::Status s;
  const v1::Job a = submit(*stub, demo(20), &s, "alice-0123456789abcdef");
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(a.owner(), "alice");
  const v1::Job b = submit(*stub, demo(20), &s, "bob-0123456789abcdef-x");
  ASSERT_TRUE(s.ok()) << s.error_message();
  auto list = [&](const std::string& token) {
    grpc::ClientContext ctx;
    ctx.AddMetadata("authorization", "Bearer " + token);
    v1::ListJobsResponse resp;
    EXPECT_TRUE(stub->ListJobs(&ctx, v1::ListJobsRequest(), &resp).ok());
    std::set<std::string> ids;
    for (const auto& j : resp.jobs()) ids.insert(j.id());
    return ids;
  };
  EXPECT_EQ(list("alice-0123456789abcdef"), std::set<std::string>{a.id()});
  EXPECT_EQ(list("bob-0123456789abcdef-x"), std::set<std::string>{b.id()});
  EXPECT_EQ(list("root-0123456789abcdef0"), (std::set<std::string>{a.id(), b.id()}));
  // Bob can neither see nor cancel Alice's job: to him it does not exist.
  EXPECT_EQ(cancel(*stub, a.id(), "bob-0123456789abcdef-x").error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(get_status(*stub, a.id(), "bob-0123456789abcdef-x").error_code(), grpc::StatusCode::NOT_FOUND);
  // The admin may cancel both.
  for (const auto& id : {a.id(), b.id()}) EXPECT_TRUE(cancel(*stub, id, "root-0123456789abcdef0").ok());
  // The data folder is the daemon's alone.
  const auto mode = std::filesystem::status(d.dir() / "data").permissions();
  EXPECT_EQ(mode & (std::filesystem::perms::group_all | std::filesystem::perms::others_all), std::filesystem::perms::none);
}

// The store says the job ended but the log has no final event (a kill -9 between the two
// writes), or the job's folder is gone: a watch still ends, with the final event from the store.
TEST(SphdHostile, AWatchEndsWhenTheFinalEventWasNeverWritten) {
  DaemonProcess d(work_dir("final_event"), {"--cpu-threads", "1"});
  auto stub = d.stub();
  const v1::Job a = submit(*stub, demo(0.02));
  const v1::Job b = submit(*stub, demo(0.02));
  for (const auto& id : {a.id(), b.id()})
    ASSERT_EQ(wait_for(*stub, id, [](const v1::Job& j) { return ended(j.state()); }).state(), v1::JOB_STATE_COMPLETED);
  d.kill9();
  // a: drop the last record of its events.pb (the final event), as if killed just before it.
  const auto log = d.job_dir(a.id()) / "events.pb";
  std::string bytes = slurp(log);
  std::size_t pos = 0, last = 0;
  while (pos + 4 <= bytes.size()) {
    const auto* u = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
    const std::size_t n = u[0] | (u[1] << 8) | (u[2] << 16) | (std::size_t(u[3]) << 24);
    last = pos;
    pos += 4 + n;
  }
  std::filesystem::resize_file(log, last);
  // b: its folder removed.
  std::filesystem::remove_all(d.job_dir(b.id()));
  d.start();
  stub = d.stub();
  for (const auto& id : {a.id(), b.id()}) {
    grpc::Status st;
    const auto events = watch(*stub, id, 0, 0, &st);
    ASSERT_TRUE(st.ok()) << st.error_message();
    ASSERT_FALSE(events.empty()) << id;
    ASSERT_TRUE(events.back().has_finished()) << id;
    EXPECT_EQ(events.back().finished().state(), v1::JOB_STATE_COMPLETED);
  }
}

// SIGHUP (a closed terminal, a reload) stops the daemon as SIGTERM does: the running job
// checkpoints, stays queued and goes on from its checkpoint, not from the start.
TEST(SphdHostile, SighupCheckpointsLikeSigterm) {
  DaemonProcess d(work_dir("sighup"), {"--cpu-threads", "1", "--progress-interval", "0.05"});
  auto stub = d.stub();
  const v1::Job j = submit(*stub, demo(0.6));
  const v1::Job mid = wait_for(*stub, j.id(), [](const v1::Job& x) { return x.progress() > 0.2; });
  EXPECT_EQ(d.stop(SIGHUP), 0);
  EXPECT_TRUE(std::filesystem::exists(d.job_dir(j.id()) / "checkpoint.h5"));
  d.start();
  stub = d.stub();
  const v1::Job done = wait_for(*stub, j.id(), [](const v1::Job& x) { return ended(x.state()); }, 300s);
  EXPECT_EQ(done.state(), v1::JOB_STATE_COMPLETED);
  const std::string log = slurp(d.job_dir(j.id()) / "job.log");
  EXPECT_NE(log.find("resum"), std::string::npos) << "the run went on from its checkpoint";
  (void)mid;
}

// The daemon's max_run_time_s: a job that runs longer ends FAILED with limit wall_time, its
// results kept, and the next job runs.
TEST(SphdHostile, AJobPastTheWallTimeLimitFails) {
  DaemonProcess d(work_dir("wall_time"), {"--cpu-threads", "1", "--max-run-time", "1"});
  auto stub = d.stub();
  const v1::Job j = submit(*stub, demo(50));
  const v1::Job next = submit(*stub, demo(0.02));
  const v1::Job done = wait_for(*stub, j.id(), [](const v1::Job& x) { return ended(x.state()); }, 60s);
  EXPECT_EQ(done.state(), v1::JOB_STATE_FAILED);
  EXPECT_EQ(done.result().failure().limit(), "wall_time") << done.result().DebugString();
  EXPECT_LT(done.result().t_end(), 50);
  EXPECT_EQ(wait_for(*stub, next.id(), [](const v1::Job& x) { return ended(x.state()); }).state(), v1::JOB_STATE_COMPLETED);
}

// A result file being written is not served (a copy could be torn); job.log is.
TEST(SphdHostile, ResultFilesOfARunningJobAreNotServed) {
  DaemonProcess d(work_dir("fetch_running"), {"--cpu-threads", "1", "--progress-interval", "0.05"});
  auto stub = d.stub();
  const v1::Job j = submit(*stub, demo(20));
  wait_for(*stub, j.id(), [](const v1::Job& x) { return x.progress() > 0.002; });
  EXPECT_EQ(fetch_file(*stub, j.id(), "frames.h5").error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_FALSE(fetch(*stub, j.id(), "job.log").empty());
}

// Only regular files inside the job's folder are served: a job.log replaced by a link to a file
// elsewhere is neither listed nor served, and once the folder is gone GetJob lists no files.
TEST(SphdHostile, ALinkInAJobFolderIsNeverServedAndARemovedFolderListsNoFiles) {
  DaemonProcess d(work_dir("fetch_links"), {"--cpu-threads", "1"});
  auto stub = d.stub();
  const v1::Job j = submit(*stub, demo(0.02));
  wait_for(*stub, j.id(), [](const v1::Job& x) { return ended(x.state()); });
  const auto dir = d.job_dir(j.id());
  const auto secret = work_dir("fetch_links") / "secret.txt";
  std::ofstream(secret) << "not for clients\n";
  std::filesystem::remove(dir / "job.log");
  std::filesystem::create_symlink(secret, dir / "job.log");
  EXPECT_EQ(fetch_file(*stub, j.id(), "job.log").error_code(), grpc::StatusCode::NOT_FOUND);
  const v1::Job listed = get(*stub, j.id());
  for (const auto& f : listed.files()) EXPECT_NE(f, "job.log") << "a link is listed as a result file";
  EXPECT_FALSE(fetch(*stub, j.id(), "summary.json").empty());
  std::filesystem::remove_all(dir);
  EXPECT_EQ(get(*stub, j.id()).files_size(), 0) << "files listed after the job's folder was removed";
  EXPECT_EQ(fetch_file(*stub, j.id(), "summary.json").error_code(), grpc::StatusCode::NOT_FOUND);
}

// A watch of a queued job says so at once, then beats while the job waits; its numbered events
// run 1, 2, 3, ... without a gap (no frames asked).
TEST(SphdHostile, AWatchOfAQueuedJobGetsItsStateAtOnceAndHeartbeats) {
  DaemonProcess d(work_dir("heartbeat"), {"--cpu-threads", "1", "--progress-interval", "0.05"});
  auto stub = d.stub();
  const v1::Job blocker = submit(*stub, demo(20));
  const v1::Job waiting = submit(*stub, demo(0.05));
  wait_for(*stub, blocker.id(), [](const v1::Job& j) { return j.state() == v1::JOB_STATE_RUNNING; });
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + 3s);
  v1::WatchJobRequest req;
  req.set_id(waiting.id());
  req.set_heartbeat_s(0.3);
  auto stream = stub->WatchJob(&ctx, req);
  std::vector<v1::JobEvent> got;
  v1::WatchJobResponse r;
  while (stream->Read(&r)) got.push_back(r.event());
  ASSERT_GE(got.size(), 5u) << "the state at once, then a beat every 0.3 s for 3 s";
  for (const auto& x : got) {
    ASSERT_TRUE(x.has_status());
    EXPECT_EQ(x.status().state(), v1::JOB_STATE_QUEUED);
  }
  // Cancel the blocker; the waiting job runs; its events are numbered without a gap.
  ASSERT_TRUE(cancel(*stub, blocker.id()).ok());
  grpc::Status st;
  const auto events = watch(*stub, waiting.id(), 0, 0, &st);
  ASSERT_TRUE(st.ok()) << st.error_message();
  std::int64_t expect = 1;
  bool gap_ok = true;
  for (const auto& x : events) gap_ok = gap_ok && x.sequence() == expect++;
  EXPECT_TRUE(gap_ok) << "numbers from 1 without a gap, frame markers included";
  int markers = 0;
  for (const auto& x : events) markers += x.has_frame() && x.frame().total() == 0;
  EXPECT_EQ(markers, 2) << "frames at 0 and 0.05 s";
}

// kill -9 while a sweep is being admitted: after the restart it is there whole or not at all.
TEST(SphdHostile, KillNineDuringAdmissionLeavesAWholeSweepOrNone) {
  DaemonProcess d(work_dir("kill9_admission"), {"--cpu-threads", "1", "--gpus", "0"});
  std::mt19937 rng(7);
  for (int round = 0; round < 4; ++round) {
    auto stub = d.stub();
    v1::SubmitSweepRequest req = one_axis("time.end_time", {});
    for (int i = 0; i < 40; ++i) req.mutable_grid()->mutable_axes(0)->add_values(std::to_string(20 + i));
    std::thread client([&] { (void)submit_sweep(*stub, req); });
    std::this_thread::sleep_for(std::chrono::milliseconds(5 + rng() % 60));
    d.kill9();
    client.join();
    d.start();
    stub = d.stub();
    grpc::ClientContext ctx;
    v1::ListJobsRequest lreq;
    lreq.set_limit(1000);
    v1::ListJobsResponse all;
    ASSERT_TRUE(stub->ListJobs(&ctx, lreq, &all).ok());
    std::map<std::string, int> per_sweep;
    for (const auto& j : all.jobs()) ++per_sweep[j.sweep_id()];
    for (const auto& [id, n] : per_sweep) EXPECT_EQ(n, 40) << "sweep " << id << " after round " << round;
  }
}

// kill -9 again and again while a job runs and checkpoints every 0.05 s (so some kills land in
// a checkpoint's write): after each restart it goes on, and it completes; a watch open across
// each kill ends (the stream breaks), and one after the last ends with the final event.
TEST(SphdHostile, KillNineDuringCheckpointWritesLosesNothing) {
  DaemonProcess d(work_dir("kill9_checkpoints"), {"--cpu-threads", "1", "--checkpoint-interval", "0.05"});
  auto stub = d.stub();
  const v1::Job j = submit(*stub, demo(0.4));
  std::mt19937 rng(11);
  for (int round = 0; round < 5; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300 + rng() % 400));
    grpc::Status ws;
    std::thread watcher([&] { watch(*stub, j.id(), 0, 0, &ws); });
    std::this_thread::sleep_for(50ms);
    d.kill9();
    watcher.join();  // it ended: a broken stream, not a hang
    d.start();
    stub = d.stub();
  }
  const v1::Job done = wait_for(*stub, j.id(), [](const v1::Job& x) { return ended(x.state()); }, 300s);
  EXPECT_EQ(done.state(), v1::JOB_STATE_COMPLETED);
  EXPECT_NEAR(done.result().t_end(), 0.4, 1e-9);
  grpc::Status st;
  const auto events = watch(*stub, j.id(), 0, 0, &st);
  ASSERT_TRUE(st.ok()) << st.error_message();
  ASSERT_TRUE(!events.empty() && events.back().has_finished());
}

// Beyond loopback without a token the daemon does not start, unless told it may.
TEST(SphdHostile, NonLoopbackWithoutTokenIsRefusedAtStart) {
  const auto dir = work_dir("open_listen");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string cmd = std::string(SPHD_PATH) + " --listen 0.0.0.0:0 --data-dir " + (dir / "data").string() +
                          " 2>" + (dir / "err").string();
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(slurp(dir / "err").find("insecure"), std::string::npos) << slurp(dir / "err");
}

// The numeric fields of a case: every number field of each message the case holds, written or
// not, the first item of each list (a list's items share their fields' rules).
void numeric_paths(const google::protobuf::Message& m, const std::string& prefix, std::vector<std::string>& out) {
  using google::protobuf::FieldDescriptor;
  const auto* d = m.GetDescriptor();
  const auto* r = m.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const FieldDescriptor* f = d->field(i);
    const std::string p = prefix.empty() ? f->name() : prefix + "." + f->name();
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      if (f->is_map()) continue;
      if (f->is_repeated() && r->FieldSize(m, f) > 0) numeric_paths(r->GetRepeatedMessage(m, f, 0), p + "[0]", out);
      if (!f->is_repeated() && r->HasField(m, f)) numeric_paths(r->GetMessage(m, f), p, out);
      continue;
    }
    const auto t = f->cpp_type();
    if (t == FieldDescriptor::CPPTYPE_STRING || t == FieldDescriptor::CPPTYPE_BOOL || t == FieldDescriptor::CPPTYPE_ENUM) continue;
    if (!f->is_repeated()) out.push_back(p);
    else if (r->FieldSize(m, f) > 0) out.push_back(p + "[0]");
  }
}

// sphctl validate FILE --set PATH=VALUE --json: "valid", "invalid" (with every error's path, or
// "unnamed" when one names none), "too_large", or "exit N".
std::string sphctl_verdict(const std::string& file, const std::string& path, const std::string& value) {
  const std::string cmd = std::string(SPHCTL_PATH) + " validate '" + file + "' --json --set '" + path + "=" + value +
                          "' 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p && std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = p ? pclose(p) : -1;
  const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (code == 0) return "valid";
  if (code == 2 && out.find("\"too_large\"") != std::string::npos) return "too_large";
  if (code == 2 && out.find("\"invalid_case\"") != std::string::npos)
    return out.find("\"path\": \"\"") != std::string::npos ? "invalid, unnamed" : "invalid";
  return "exit " + std::to_string(code);
}

// Every numeric field of three cases that between them hold every part (one fluid in a tank; two
// phases through open boundaries; moving, turned and cut walls) at 0, ±1e300, ±1e-300, NaN and ±Inf,
// through sphd (validate_only) and through `sphctl validate`: each value is accepted or refused,
// INVALID_ARGUMENT naming a field or RESOURCE_EXHAUSTED for a size, never UNKNOWN; and both say
// the same. The daemon runs with sphctl's default limits (max_particles 1e7).
TEST(SphdHostile, EveryNumericFieldAtTheExtremesIsJudgedAlikeBySphdAndSphctl) {
  DaemonProcess d(work_dir("extremes"), {"--cpu-threads", "1", "--max-particles", "10000000"}, kAddressSpace);
  auto stub = d.stub();
  const std::vector<std::pair<std::string, std::string>> bases = {
      {"demo.yaml", ""}, {"duct_inlet_2d.yaml", "5e-4"}, {"y_junction_2d.yaml", "1e-3"}};
  const std::vector<std::string> values = {"0", "1e300", "-1e300", "1e-300", "-1e-300", ".nan", ".inf", "-.inf"};
  int tried = 0, accepted = 0;
  for (const auto& [name, coarse] : bases) {
    std::string file = std::string(SPH_CASES_DIR) + "/" + name;
    std::string text = slurp(file);
    if (!coarse.empty()) {  // a coarser copy: the same parts, a scene built in a fraction of a second
      text = std::regex_replace(text, std::regex("particle_spacing: [0-9.e-]+"), "particle_spacing: " + coarse);
      file = (work_dir("extremes") / name).string();
      std::ofstream(file) << text;
    }
    std::vector<std::string> paths;
    numeric_paths(caselib::parse_case(text), "", paths);
    ASSERT_GT(paths.size(), 20u) << name;
    for (const auto& path : paths)
      for (const auto& value : values) {
        grpc::ClientContext ctx;
        ctx.set_deadline(std::chrono::system_clock::now() + 60s);
        v1::SubmitCaseRequest req;
        req.set_case_text(text);
        req.set_validate_only(true);
        req.set_device(v1::DEVICE_CPU);
        auto* o = req.add_overrides();
        o->set_path(path);
        o->set_value(value);
        v1::SubmitCaseResponse resp;
        const grpc::Status st = stub->SubmitCase(&ctx, req, &resp);
        const std::string what = name + " " + path + " = " + value;
        const auto code = st.error_code();
        ASSERT_TRUE(code == grpc::StatusCode::OK || code == grpc::StatusCode::INVALID_ARGUMENT ||
                    code == grpc::StatusCode::RESOURCE_EXHAUSTED)
            << what << ": " << code << " " << st.error_message();
        const std::string daemon = code == grpc::StatusCode::OK                 ? "valid"
                                   : code == grpc::StatusCode::RESOURCE_EXHAUSTED ? "too_large"
                                                                                  : "invalid";
        EXPECT_EQ(sphctl_verdict(file, path, value), daemon) << what << ": sphd says " << st.error_message();
        ++tried;
        accepted += code == grpc::StatusCode::OK;
      }
  }
  EXPECT_EQ(submit(*stub, demo(0.02)).state(), v1::JOB_STATE_QUEUED) << "the daemon still serves";
  std::printf("[hostile] %d values of numeric fields, %d accepted\n", tried, accepted);
}

// A server that names files outside the fetch folder: sphctl writes none of them.
class PathTrickServer final : public v1::SimulationService::Service {
 public:
  grpc::Status GetJob(grpc::ServerContext*, const v1::GetJobRequest* req, v1::GetJobResponse* out) override {
    out->mutable_job()->set_id(req->id());
    out->mutable_job()->set_state(v1::JOB_STATE_COMPLETED);
    out->mutable_job()->add_files("../../pwned.txt");
    return grpc::Status::OK;
  }
  grpc::Status FetchFile(grpc::ServerContext*, const v1::FetchFileRequest*,
                         grpc::ServerWriter<v1::FetchFileResponse>* w) override {
    v1::FetchFileResponse c;
    c.set_data("pwned");
    c.set_total_size(5);
    c.set_last(true);
    w->Write(c);
    return grpc::Status::OK;
  }
};

TEST(SphdHostile, FetchWritesNoPathAServerOrAUserNames) {
  PathTrickServer service;
  int port = 0;
  grpc::ServerBuilder b;
  b.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
  b.RegisterService(&service);
  auto server = b.BuildAndStart();
  ASSERT_GT(port, 0);
  const auto dir = work_dir("fetch_tricks");
  std::filesystem::remove_all(dir);
  const auto out = dir / "a" / "b";
  const std::string server_flag = " --server 127.0.0.1:" + std::to_string(port);
  const std::string sphctl = std::string(SPHCTL_PATH);
  // The server's name: refused (exit 5, the server's fault), nothing written above the folder.
  int rc = std::system((sphctl + " fetch j1 -o " + out.string() + server_flag + " 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 5);
  EXPECT_FALSE(std::filesystem::exists(dir / "pwned.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "pwned.txt.part"));
  // The user's own --file: refused (exit 2), no .part left anywhere.
  rc = std::system((sphctl + " fetch j1 -o " + out.string() + server_flag + " --file ../../evil 2>/dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "evil.part"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a" / "evil.part"));
  server->Shutdown();
}

}  // namespace
}  // namespace sph::test
