// The service without gRPC: the JobService the gRPC server (and any other front end) calls,
// driven directly: who may call, a bad case refused with every field, a job submitted, watched
// to its end through a plain callback, fetched, and hidden from another user.
#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>

#include <filesystem>
#include <functional>
#include <set>

#include "sph/server/job_service.hpp"
#include "sph/server/scheduler.hpp"
#include "sph/caselib/case_file.hpp"

namespace sph::server {
namespace {

struct Daemon {
  std::filesystem::path dir;
  std::shared_ptr<spdlog::logger> log;
  JobStore store;
  JobEventHub hub;
  Scheduler scheduler;
  JobService service;

  static std::filesystem::path fresh(const std::string& name) {
    const auto d = std::filesystem::temp_directory_path() / ("sph_job_service_" + name);
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d / "jobs");
    return d;
  }
  explicit Daemon(const std::string& name, bool cluster = false)
      : dir(fresh(name)),
        log(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>())),
        store(dir / "jobs.db"),
        hub(dir / "jobs"),
        scheduler(store, hub, {dir / "jobs", 0, 1, 1, 0, 0.05, 0}, log, {}),
        service(store, hub, scheduler,
                {dir / "jobs", AccessTable::parse("alice-token-0123456789 alice\nbob-token-0123456789ab bob\n", "tokens"),
                 0, 10, {}, cluster},
                log) {
    scheduler.start();
  }
  ~Daemon() {
    service.begin_shutdown();
    scheduler.shutdown();
  }
  Caller as(const std::string& token) {
    Caller who;
    const std::string header = "Bearer " + token;
    EXPECT_FALSE(service.authenticate(&header, who));
    return who;
  }
};

v1::SubmitCaseRequest small_demo() {
  v1::SubmitCaseRequest req;
  *req.mutable_spec() = caselib::load_case_file(std::string(SPH_CASES_DIR) + "/demo.yaml");
  req.mutable_spec()->set_particle_spacing(0.04);
  req.mutable_spec()->mutable_time()->set_end_time(0.02);
  req.set_device(v1::DEVICE_CPU);
  return req;
}

TEST(JobService, TokensNameTheCaller) {
  Daemon d("tokens");
  Caller who;
  auto r = d.service.authenticate(nullptr, who);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->code, RefusalCode::kUnauthenticated);
  EXPECT_EQ(r->reason, "TOKEN_MISSING");
  const std::string wrong = "Bearer nope";
  r = d.service.authenticate(&wrong, who);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->reason, "TOKEN_INVALID");
  EXPECT_EQ(d.as("alice-token-0123456789").user, "alice");
}

TEST(JobService, ClusterOptionsNeedADaemonWithACluster) {
  Daemon d("cluster_local");
  auto req = small_demo();
  req.mutable_cluster()->set_partition("gpu");
  v1::SubmitCaseResponse out;
  auto r = d.service.submit_case(d.as("alice-token-0123456789"), &req, &out);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->violations.size(), 1u);
  EXPECT_EQ(r->violations[0].first, "cluster");
  EXPECT_NE(r->message.find("backend local"), std::string::npos) << r->message;
}

TEST(JobService, ClusterOptionsAreSlurmWordsAndTimes) {
  Daemon d("cluster_slurm", true);
  const Caller alice = d.as("alice-token-0123456789");
  struct Bad {
    const char* field;
    std::function<void(v1::ClusterRequest&)> set;
  };
  const Bad bad[] = {
      {"cluster.partition", [](v1::ClusterRequest& c) { c.set_partition("--exclusive"); }},
      {"cluster.account", [](v1::ClusterRequest& c) { c.set_account("cfd team"); }},
      {"cluster.qos", [](v1::ClusterRequest& c) { c.set_qos("normal\n#SBATCH --exclusive"); }},
      {"cluster.time_limit", [](v1::ClusterRequest& c) { c.set_time_limit("4 hours"); }},
      {"cluster.time_limit", [](v1::ClusterRequest& c) { c.set_time_limit("1:2:3:4"); }},
  };
  for (const auto& b : bad) {
    auto req = small_demo();
    b.set(*req.mutable_cluster());
    v1::SubmitCaseResponse out;
    auto r = d.service.submit_case(alice, &req, &out);
    ASSERT_TRUE(r) << b.field;
    ASSERT_EQ(r->violations.size(), 1u);
    EXPECT_EQ(r->violations[0].first, b.field) << r->message;
  }
  for (const char* t : {"90", "30:00", "4:00:00", "1-00", "2-12:30", "1-00:00:00", "UNLIMITED"}) {
    auto req = small_demo();
    req.mutable_cluster()->set_time_limit(t);
    req.mutable_cluster()->set_partition("gpu,gpu-long");
    req.set_validate_only(true);
    v1::SubmitCaseResponse out;
    EXPECT_FALSE(d.service.submit_case(alice, &req, &out)) << t;
  }
  // What was asked stays on the job's record.
  auto req = small_demo();
  req.mutable_cluster()->set_qos("high");
  v1::SubmitCaseResponse out;
  ASSERT_FALSE(d.service.submit_case(alice, &req, &out));
  EXPECT_EQ(out.job().cluster().qos(), "high");
}

TEST(JobService, AFeedFasterThanATenthOfTheSoundSpeedIsRefusedAtAdmission) {
  Daemon d("feed_speed");
  const Caller alice = d.as("alice-token-0123456789");
  struct Fast {
    const char* file;
    const char* path;
    const char* value;
    const char* field;
  };
  // duct_inlet_2d: c0 = 4 m/s, so an inlet of 0.5 m/s is over c0 / 10; y_junction_2d: c0 = 15 m/s
  // and walls[0] is the oil piston.
  const Fast fast[] = {{"duct_inlet_2d.yaml", "open_boundaries.inlet[0].velocity", "0.5", "open_boundaries.inlet[0].velocity"},
                       {"y_junction_2d.yaml", "walls[0].motion.velocity.x", "2", "walls[0].motion.velocity"}};
  for (const auto& f : fast) {
    v1::SubmitCaseRequest req;
    *req.mutable_spec() = caselib::load_case_file(std::string(SPH_CASES_DIR) + "/" + f.file);
    auto* o = req.add_overrides();
    o->set_path(f.path);
    o->set_value(f.value);
    req.set_device(v1::DEVICE_CPU);
    req.set_validate_only(true);
    v1::SubmitCaseResponse out;
    auto r = d.service.submit_case(alice, &req, &out);
    ASSERT_TRUE(r) << f.file;
    // The sound-speed refusal first; the same piston, twice as fast, may also break another rule
    // (every failed rule is reported at once).
    ASSERT_GE(r->violations.size(), 1u) << r->message;
    EXPECT_EQ(r->violations[0].first, f.field) << r->message;
    EXPECT_NE(r->message.find("c0 >= 10 x"), std::string::npos) << r->message;
  }
}

// A piston whose travel over the run is longer than its reservoir, and an outlet that nothing
// feeds, are refused before the run, each naming its field and why.
TEST(JobService, APistonThatWouldCrushItsReservoirOrAnOutletNothingFeedsIsRefused) {
  Daemon d("piston_travel");
  const Caller alice = d.as("alice-token-0123456789");
  const auto admit = [&](const std::vector<std::pair<std::string, std::string>>& overrides) {
    v1::SubmitCaseRequest req;
    *req.mutable_spec() = caselib::load_case_file(std::string(SPH_CASES_DIR) + "/y_junction_2d.yaml");
    for (const auto& [path, value] : overrides) {
      auto* o = req.add_overrides();
      o->set_path(path);
      o->set_value(value);
    }
    req.set_device(v1::DEVICE_CPU);
    req.set_validate_only(true);
    v1::SubmitCaseResponse out;
    return d.service.submit_case(alice, &req, &out);
  };
  // The water piston (walls[9]) is 1.05 m from the contraction's plate (walls[12] and [13]):
  // at 0.25 m/s it stops 5 cm short in 4 s; at 0.3 m/s it reaches the plate at 3.5 s.
  EXPECT_FALSE(admit({}));
  const auto fast = admit({{"walls[9].motion.velocity.x", "0.3"}});
  ASSERT_TRUE(fast);
  ASSERT_EQ(fast->violations.size(), 1u) << fast->message;
  EXPECT_EQ(fast->violations[0].first, "walls[9].motion.velocity");
  EXPECT_NE(fast->message.find("reach walls[12] at t = 3.5 s"), std::string::npos) << fast->message;
  // Stopped in time, or run for less, it is accepted.
  EXPECT_FALSE(admit({{"walls[9].motion.velocity.x", "0.3"}, {"walls[9].motion.stop_time", "3.4"}}));
  EXPECT_FALSE(admit({{"walls[9].motion.velocity.x", "0.3"}, {"time.end_time", "3.4"}}));
  // Both pistons still: the outlet alone would drain the duct.
  const auto drained = admit({{"walls[0].motion.velocity.x", "0"}, {"walls[9].motion.velocity.x", "0"}});
  ASSERT_TRUE(drained);
  ASSERT_EQ(drained->violations.size(), 1u) << drained->message;
  EXPECT_EQ(drained->violations[0].first, "open_boundaries.inlet");
  EXPECT_NE(drained->message.find("drain"), std::string::npos) << drained->message;
}

TEST(JobService, ABadCaseIsRefusedWithEveryField) {
  Daemon d("bad_case");
  auto req = small_demo();
  req.mutable_spec()->set_particle_spacing(-1);
  req.mutable_spec()->mutable_fluid()->set_density(0);
  v1::SubmitCaseResponse out;
  const auto r = d.service.submit_case(d.as("alice-token-0123456789"), &req, &out);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->code, RefusalCode::kInvalidArgument);
  std::set<std::string> fields;
  for (const auto& [f, why] : r->violations) fields.insert(f);
  EXPECT_TRUE(fields.count("particle_spacing"));
  EXPECT_TRUE(fields.count("fluid.density"));
  v1::ListJobsResponse all;
  const v1::ListJobsRequest everything;
  ASSERT_FALSE(d.service.list_jobs(d.as("alice-token-0123456789"), &everything, &all));
  EXPECT_EQ(all.jobs_size(), 0) << "nothing queued";
}

TEST(JobService, SubmitWatchFetchAndHideFromOthers) {
  Daemon d("submit");
  const Caller alice = d.as("alice-token-0123456789"), bob = d.as("bob-token-0123456789ab");
  const auto req = small_demo();
  v1::SubmitCaseResponse submitted;
  ASSERT_FALSE(d.service.submit_case(alice, &req, &submitted));
  const v1::Job& job = submitted.job();
  EXPECT_EQ(job.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(job.owner(), "alice");
  // Watched through a plain callback, to the final event.
  v1::WatchJobRequest w;
  w.set_id(job.id());
  std::vector<v1::JobEvent> events;
  const auto r = d.service.watch_job(
      alice, &w, [&](const v1::JobEvent& e) { return events.push_back(e), true; }, [] { return false; });
  EXPECT_FALSE(r);
  ASSERT_FALSE(events.empty());
  EXPECT_TRUE(events.front().has_status()) << "the job's state first";
  ASSERT_TRUE(events.back().has_finished());
  EXPECT_EQ(events.back().finished().state(), v1::JOB_STATE_COMPLETED);
  // Fetched in chunks; a name with a path in it is not served.
  v1::FetchFileRequest f;
  f.set_job_id(job.id());
  f.set_name("summary.json");
  std::string data;
  EXPECT_FALSE(d.service.fetch_file(
      alice, &f, [&](const v1::FetchFileResponse& c) { return data += c.data(), true; }, [] { return false; }));
  EXPECT_NE(data.find("\"status\": \"completed\""), std::string::npos);
  f.set_name("../jobs.db");
  const auto trick = d.service.fetch_file(alice, &f, [](const v1::FetchFileResponse&) { return true; }, [] { return false; });
  ASSERT_TRUE(trick);
  EXPECT_EQ(trick->code, RefusalCode::kNotFound);
  // Bob sees none of it.
  v1::GetJobRequest g;
  g.set_id(job.id());
  v1::GetJobResponse got;
  const auto hidden = d.service.get_job(bob, &g, &got);
  ASSERT_TRUE(hidden);
  EXPECT_EQ(hidden->code, RefusalCode::kNotFound);
  v1::ListJobsRequest l;
  v1::ListJobsResponse listed;
  ASSERT_FALSE(d.service.list_jobs(bob, &l, &listed));
  EXPECT_EQ(listed.jobs_size(), 0);
}

TEST(JobService, ASweepLargerThanTheQueueIsRefusedBeforeItIsBuilt) {
  Daemon d("sweep");
  v1::SubmitSweepRequest req;
  *req.mutable_base() = small_demo().spec();
  auto* a = req.mutable_grid()->add_axes();
  a->set_path("time.end_time");
  for (int i = 0; i < 11; ++i) a->add_values("0.01");
  v1::SubmitSweepResponse out;
  const auto r = d.service.submit_sweep(d.as("alice-token-0123456789"), &req, &out);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->code, RefusalCode::kResourceExhausted);
  EXPECT_EQ(r->reason, "SWEEP_TOO_LARGE") << "11 points, max_queued 10";
}

}  // namespace
}  // namespace sph::server
