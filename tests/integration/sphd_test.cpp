// sphd as a client meets it: a real daemon on 127.0.0.1, started by each test (DaemonProcess),
// driven through its gRPC API. Submit, watch to the end and resume a watch; cancel; a sweep of
// four; kill -9 mid-run and restart with nothing lost; SIGTERM; 20 watchers on one job and a
// stalled one; a bounded fuzz of malformed cases; the token; the refusals.
#include <google/protobuf/util/time_util.h>
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <functional>
#include <set>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "daemon_process.hpp"
#include "sphd_client.hpp"
#include "grpc/health/v1/health.grpc.pb.h"
#include "sph/caselib/case_file.hpp"

namespace sph::test {
namespace {

TEST(Sphd, SubmitWatchToTheEndResumeAndFetch) {
  DaemonProcess d(work_dir("submit"), {"--cpu-threads", "1", "--progress-interval", "0.05"});
  auto stub = d.stub();
  const v1::Job job = submit(*stub, demo(0.1));
  ASSERT_FALSE(job.id().empty());
  EXPECT_EQ(job.state(), v1::JOB_STATE_QUEUED);
  EXPECT_EQ(job.name(), "demo_dam_break");

  grpc::Status st;
  const auto events = watch(*stub, job.id(), 0, 500, &st);
  ASSERT_TRUE(st.ok()) << st.error_message();
  ASSERT_FALSE(events.empty());
  ASSERT_TRUE(events.back().has_finished());
  EXPECT_EQ(events.back().finished().state(), v1::JOB_STATE_COMPLETED);
  int progress = 0, logs = 0, frames_whole = 0;
  std::int64_t last = 0;
  for (const auto& e : events) {
    if (e.has_frame()) {
      EXPECT_LE(e.frame().total(), 500);
      EXPECT_EQ(e.frame().position_size(), 3 * e.frame().pressure_size());
      frames_whole += e.frame().last();
      continue;
    }
    EXPECT_GT(e.sequence(), last) << "sequence numbers increase";
    last = e.sequence();
    progress += e.has_progress();
    logs += e.has_log();
  }
  EXPECT_GE(progress, 2);
  EXPECT_GE(logs, 2);
  EXPECT_GE(frames_whole, 1);
  const v1::Job done = events.back().finished();
  EXPECT_NEAR(done.result().t_end(), 0.1, 1e-9);
  EXPECT_EQ(done.result().status(), "completed");
  EXPECT_GT(done.result().particle_steps_per_s(), 0);

  // A watcher that reconnects after event k gets exactly the events after k.
  std::vector<const v1::JobEvent*> plain;
  for (const auto& e : events)
    if (!e.has_frame() || e.frame().total() == 0) plain.push_back(&e);  // frame markers, not particle chunks
  const std::size_t k = plain.size() / 2;
  const auto resumed = watch(*stub, job.id(), plain[k]->sequence());
  ASSERT_EQ(resumed.size(), plain.size() - k - 1);
  for (std::size_t i = 0; i < resumed.size(); ++i) EXPECT_EQ(resumed[i].sequence(), plain[k + 1 + i]->sequence());
  // After the final event there is nothing more, and the stream ends.
  EXPECT_TRUE(watch(*stub, job.id(), events.back().sequence()).empty());

  // The result files, whole and from an offset.
  const v1::Job fetched = get(*stub, job.id());
  EXPECT_EQ(fetched.state(), v1::JOB_STATE_COMPLETED);
  ASSERT_GE(fetched.files_size(), 4);
  const std::string summary = fetch(*stub, job.id(), "summary.json");
  EXPECT_EQ(summary, slurp(d.job_dir(job.id()) / "summary.json"));
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos);
  const std::string h5 = fetch(*stub, job.id(), "frames.h5");
  EXPECT_EQ(h5, slurp(d.job_dir(job.id()) / "frames.h5"));
  EXPECT_EQ(fetch(*stub, job.id(), "frames.h5", 100), h5.substr(100));
  // Only the listed files are served: no path leaves the job's folder.
  grpc::ClientContext ctx;
  v1::FetchFileRequest req;
  req.set_job_id(job.id());
  req.set_name("../../jobs.db");
  auto stream = stub->FetchFile(&ctx, req);
  v1::FetchFileResponse c;
  EXPECT_FALSE(stream->Read(&c));
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST(Sphd, CancelRunningAndQueuedJobs) {
  DaemonProcess d(work_dir("cancel"), {"--cpu-threads", "1"});
  auto stub = d.stub();
  const v1::Job running = submit(*stub, demo(20));
  const v1::Job queued = submit(*stub, demo(20));
  wait_for(*stub, running.id(), [](const v1::Job& j) { return j.state() == v1::JOB_STATE_RUNNING && j.progress() > 0; });
  EXPECT_EQ(get(*stub, queued.id()).state(), v1::JOB_STATE_QUEUED) << "one CPU slot: the second job waits";

  auto cancel = [&](const std::string& id, v1::Job* out) {
    grpc::ClientContext ctx;
    v1::CancelJobRequest req;
    req.set_id(id);
    v1::CancelJobResponse resp;
    const auto s = stub->CancelJob(&ctx, req, &resp);
    *out = resp.job();
    return s;
  };
  v1::Job j;
  ASSERT_TRUE(cancel(queued.id(), &j).ok());
  EXPECT_EQ(j.state(), v1::JOB_STATE_CANCELLED);
  ASSERT_TRUE(cancel(running.id(), &j).ok());
  const v1::Job c = wait_for(*stub, running.id(), [](const v1::Job& j) { return ended(j.state()); });
  EXPECT_EQ(c.state(), v1::JOB_STATE_CANCELLED);
  EXPECT_EQ(c.result().status(), "cancelled");
  EXPECT_LT(c.result().t_end(), 20);
  const auto events = watch(*stub, running.id());
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().finished().state(), v1::JOB_STATE_CANCELLED);

  EXPECT_EQ(cancel(running.id(), &j).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(cancel("j-no-such-job", &j).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(d.stop(), 0);
}

TEST(Sphd, HigherPriorityRunsFirstThenFirstComeFirstServed) {
  DaemonProcess d(work_dir("priority"), {"--cpu-threads", "1"});
  auto stub = d.stub();
  const v1::Job blocker = submit(*stub, demo(20));
  wait_for(*stub, blocker.id(), [](const v1::Job& j) { return j.state() == v1::JOB_STATE_RUNNING; });
  auto submit_with = [&](int priority) {
    grpc::ClientContext ctx;
    v1::SubmitCaseRequest req;
    *req.mutable_spec() = demo(0.02);
    req.set_device(v1::DEVICE_CPU);
    req.set_priority(priority);
    v1::SubmitCaseResponse j;
    EXPECT_TRUE(stub->SubmitCase(&ctx, req, &j).ok());
    return j.job();
  };
  const v1::Job low1 = submit_with(0), low2 = submit_with(0), high = submit_with(5);
  {
    grpc::ClientContext ctx;
    v1::CancelJobRequest req;
    req.set_id(blocker.id());
    v1::CancelJobResponse j;
    ASSERT_TRUE(stub->CancelJob(&ctx, req, &j).ok());
  }
  std::vector<v1::Job> done;
  for (const auto& id : {low1.id(), low2.id(), high.id()})
    done.push_back(wait_for(*stub, id, [](const v1::Job& j) { return ended(j.state()); }));
  using google::protobuf::util::TimeUtil;
  EXPECT_LT(TimeUtil::TimestampToNanoseconds(done[2].start_time()), TimeUtil::TimestampToNanoseconds(done[0].start_time()))
      << "priority 5 before priority 0";
  EXPECT_LT(TimeUtil::TimestampToNanoseconds(done[0].start_time()), TimeUtil::TimestampToNanoseconds(done[1].start_time()))
      << "within one priority, in submission order";
}

TEST(Sphd, SweepOfFour) {
  DaemonProcess d(work_dir("sweep"), {"--cpu-threads", "2", "--cpu-threads-per-job", "1"});
  auto stub = d.stub();
  v1::SubmitSweepRequest req;
  *req.mutable_base() = demo(0.05);
  auto* a = req.mutable_grid()->add_axes();
  a->set_path("fluid_blocks[0].velocity.x");
  a->add_values("0");
  a->add_values("0.5");
  auto* b = req.mutable_grid()->add_axes();
  b->set_path("particle_spacing");
  b->add_values("0.04");
  b->add_values("0.05");
  req.set_device(v1::DEVICE_CPU);
  req.set_label("four points");
  v1::Sweep sweep;
  {
    grpc::ClientContext ctx;
    v1::SubmitSweepResponse resp;
    const auto s = stub->SubmitSweep(&ctx, req, &resp);
    ASSERT_TRUE(s.ok()) << s.error_message();
    sweep = resp.sweep();
  }
  ASSERT_EQ(sweep.total(), 4);
  ASSERT_EQ(sweep.job_ids_size(), 4);
  std::set<std::string> combos;
  for (const auto& id : sweep.job_ids()) {
    const v1::Job j = wait_for(*stub, id, [](const v1::Job& j) { return ended(j.state()); });
    EXPECT_EQ(j.state(), v1::JOB_STATE_COMPLETED) << id;
    EXPECT_EQ(j.sweep_id(), sweep.id());
    EXPECT_EQ(j.label(), "four points");
    ASSERT_EQ(j.overrides_size(), 2);
    combos.insert(j.overrides(0).value() + "," + j.overrides(1).value());
  }
  EXPECT_EQ(combos, (std::set<std::string>{"0,0.04", "0,0.05", "0.5,0.04", "0.5,0.05"}));
  {
    grpc::ClientContext ctx;
    v1::GetSweepRequest g;
    g.set_id(sweep.id());
    v1::GetSweepResponse resp;
    ASSERT_TRUE(stub->GetSweep(&ctx, g, &resp).ok());
    sweep = resp.sweep();
    EXPECT_EQ(sweep.completed(), 4);
    EXPECT_EQ(sweep.failed(), 0);
  }
  {
    grpc::ClientContext ctx;
    v1::ListJobsRequest l;
    l.set_sweep_id(sweep.id());
    v1::ListJobsResponse resp;
    ASSERT_TRUE(stub->ListJobs(&ctx, l, &resp).ok());
    EXPECT_EQ(resp.jobs_size(), 4);
  }
  // One bad point refuses the whole sweep, naming the point and the field; nothing is queued.
  a->set_values(1, "fast");
  grpc::ClientContext ctx;
  v1::SubmitSweepResponse refused;
  const auto s = stub->SubmitSweep(&ctx, req, &refused);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("points[2]"), std::string::npos) << s.error_message();
  EXPECT_NE(s.error_message().find("fluid_blocks[0].velocity.x"), std::string::npos) << s.error_message();
  grpc::ClientContext lctx;
  v1::ListJobsResponse all;
  ASSERT_TRUE(stub->ListJobs(&lctx, v1::ListJobsRequest(), &all).ok());
  EXPECT_EQ(all.jobs_size(), 4);
}

TEST(Sphd, KillNineMidRunLosesNothing) {
  const std::vector<std::string> args = {"--cpu-threads", "1", "--checkpoint-interval", "0.3"};
  DaemonProcess d(work_dir("kill9"), args);
  auto stub = d.stub();
  const v1::Job a = submit(*stub, demo(1.0));
  const v1::Job b = submit(*stub, demo(0.1));
  const v1::Job c = submit(*stub, demo(0.1));
  wait_for(*stub, a.id(), [&](const v1::Job&) { return std::filesystem::exists(d.job_dir(a.id()) / "checkpoint.h5"); });
  ASSERT_EQ(get(*stub, a.id()).state(), v1::JOB_STATE_RUNNING) << "killed mid-run";
  d.kill9();
  d.start();
  stub = d.stub();
  for (const auto& id : {a.id(), b.id(), c.id()}) {
    const v1::Job j = wait_for(*stub, id, [](const v1::Job& j) { return ended(j.state()); }, 180s);
    EXPECT_EQ(j.state(), v1::JOB_STATE_COMPLETED) << id;
  }
  const v1::Job done = get(*stub, a.id());
  EXPECT_NEAR(done.result().t_end(), 1.0, 1e-9);
  // The interrupted job went on from its checkpoint, and its events continued their numbering.
  const auto events = watch(*stub, a.id());
  bool resumed = false;
  std::int64_t last = 0;
  for (const auto& e : events) {
    EXPECT_GT(e.sequence(), last);
    last = e.sequence();
    if (e.has_log() && e.log().text().find("resumed from the checkpoint") != std::string::npos) resumed = true;
  }
  EXPECT_TRUE(resumed);
  EXPECT_NE(done.result().summary_json().find("\"resumed_from_t\""), std::string::npos);
}

TEST(Sphd, SigtermCheckpointsAndTheJobGoesOnAfterRestart) {
  DaemonProcess d(work_dir("sigterm"), {"--cpu-threads", "1", "--checkpoint-interval", "100"});
  auto stub = d.stub();
  const v1::Job a = submit(*stub, demo(0.6));
  wait_for(*stub, a.id(), [](const v1::Job& j) { return j.state() == v1::JOB_STATE_RUNNING && j.progress() > 0.05; });
  EXPECT_EQ(d.stop(), 0) << "a clean stop";
  // The checkpoint was written at the stop (the interval, 100 s, never came).
  EXPECT_TRUE(std::filesystem::exists(d.job_dir(a.id()) / "checkpoint.h5"));
  d.start();
  stub = d.stub();
  EXPECT_NE(get(*stub, a.id()).state(), v1::JOB_STATE_COMPLETED);
  const v1::Job j = wait_for(*stub, a.id(), [](const v1::Job& j) { return ended(j.state()); });
  EXPECT_EQ(j.state(), v1::JOB_STATE_COMPLETED);
  EXPECT_NE(j.result().summary_json().find("\"resumed_from_t\""), std::string::npos);
}

TEST(Sphd, TwentyWatchersAndAStalledOne) {
  DaemonProcess d(work_dir("watchers"), {"--cpu-threads", "1", "--progress-interval", "0.05"});
  auto stub = d.stub();
  v1::CaseSpec spec = demo(0.3);
  spec.mutable_time()->set_output_interval(0.01);
  const v1::Job job = submit(*stub, spec);
  // A watcher that reads one event and then stops reading, holding its stream open.
  grpc::ClientContext stalled_ctx;
  v1::WatchJobRequest sreq;
  sreq.set_id(job.id());
  sreq.set_frame_particle_budget(100000);
  auto stalled = stub->WatchJob(&stalled_ctx, sreq);
  v1::WatchJobResponse first;
  ASSERT_TRUE(stalled->Read(&first));

  std::vector<std::vector<std::int64_t>> seen(20);
  std::vector<v1::JobState> final_state(20, v1::JOB_STATE_UNSPECIFIED);
  std::vector<std::thread> threads;
  for (int w = 0; w < 20; ++w)
    threads.emplace_back([&, w] {
      auto s = d.stub();
      for (const auto& e : watch(*s, job.id(), 0, w % 2 ? 2000 : 0)) {
        if (!e.has_frame()) seen[std::size_t(w)].push_back(e.sequence());
        if (e.has_finished()) final_state[std::size_t(w)] = e.finished().state();
      }
    });
  for (auto& t : threads) t.join();
  for (int w = 0; w < 20; ++w) {
    EXPECT_EQ(final_state[std::size_t(w)], v1::JOB_STATE_COMPLETED) << "watcher " << w;
    EXPECT_EQ(seen[std::size_t(w)], seen[0]) << "watcher " << w << " saw every progress and log event";
  }
  EXPECT_GE(seen[0].size(), 5u);
  stalled_ctx.TryCancel();
  // The daemon still answers.
  EXPECT_EQ(get(*stub, job.id()).state(), v1::JOB_STATE_COMPLETED);
}

// Mutations that make a case invalid, each applied to the valid demo case.
using Mutation = std::function<void(v1::CaseSpec&, std::mt19937&)>;

std::vector<Mutation> invalid_mutations() {
  const double bad[] = {0.0, -1.0, -1e-9, 1e300, std::nan(""), HUGE_VAL};
  return {
      [=](v1::CaseSpec& c, std::mt19937& r) { c.set_particle_spacing(bad[r() % 6]); },
      [](v1::CaseSpec& c, std::mt19937& r) { c.set_dimensions(std::array{0, 1, 4, -1, 7}[r() % 5]); },
      [=](v1::CaseSpec& c, std::mt19937& r) { c.mutable_fluid()->set_density(-std::abs(bad[r() % 6]) - 1); },
      [=](v1::CaseSpec& c, std::mt19937& r) { c.mutable_time()->set_end_time(r() % 2 ? -1.0 : std::nan("")); },
      [](v1::CaseSpec& c, std::mt19937&) {
        if (c.fluid_blocks_size() == 0) return c.clear_fluid_blocks();
        auto* b = c.mutable_fluid_blocks(0)->mutable_box();
        b->mutable_min()->set_x(b->max().x() + 0.5);  // min beyond max
      },
      [](v1::CaseSpec& c, std::mt19937&) { c.clear_fluid_blocks(); },
      [](v1::CaseSpec& c, std::mt19937& r) { c.mutable_smoothing()->set_kernel(v1::Kernel(50 + int(r() % 50))); },
      [](v1::CaseSpec& c, std::mt19937&) { c.mutable_gravity()->set_z(-9.81); },
      [](v1::CaseSpec& c, std::mt19937&) { c.set_name("no spaces / or slashes"); },
      [](v1::CaseSpec& c, std::mt19937& r) { c.mutable_time()->set_cfl(r() % 2 ? -0.1 : 5.0); },
  };
}

// Sets one number somewhere in the case (found by reflection) to NaN or ±infinity.
void poison_a_number(google::protobuf::Message& m, std::mt19937& r) {
  using google::protobuf::FieldDescriptor;
  std::vector<std::pair<google::protobuf::Message*, const FieldDescriptor*>> numbers;
  std::function<void(google::protobuf::Message&)> walk = [&](google::protobuf::Message& msg) {
    const auto* refl = msg.GetReflection();
    std::vector<const FieldDescriptor*> fields;
    refl->ListFields(msg, &fields);
    for (const auto* f : fields) {
      if (f->is_repeated()) {
        if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE)
          for (int i = 0; i < refl->FieldSize(msg, f); ++i) walk(*refl->MutableRepeatedMessage(&msg, f, i));
      } else if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
        walk(*refl->MutableMessage(&msg, f));
      } else if (f->cpp_type() == FieldDescriptor::CPPTYPE_DOUBLE) {
        numbers.emplace_back(&msg, f);
      }
    }
  };
  walk(m);
  ASSERT_FALSE(numbers.empty());
  auto [msg, f] = numbers[r() % numbers.size()];
  const double v[] = {std::nan(""), HUGE_VAL, -HUGE_VAL};
  msg->GetReflection()->SetDouble(msg, f, v[r() % 3]);
}

TEST(Sphd, BoundedFuzzOfMalformedCasesIsRefusedAndTheDaemonKeepsServing) {
  DaemonProcess d(work_dir("fuzz"), {"--cpu-threads", "1"});
  auto stub = d.stub();
  std::mt19937 rng(20261214);
  const auto mutations = invalid_mutations();
  int refused = 0;
  for (int i = 0; i < 300; ++i) {
    v1::CaseSpec c = demo(0.05);
    const int n = 1 + int(rng() % 3);
    for (int k = 0; k < n; ++k) {
      if (rng() % 3 == 0) poison_a_number(c, rng);
      else mutations[rng() % mutations.size()](c, rng);
    }
    grpc::Status s;
    submit(*stub, c, &s);
    ASSERT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << "case " << i << ": " << c.DebugString();
    EXPECT_NE(s.error_message().find(": "), std::string::npos) << "the field is named: " << s.error_message();
    ++refused;
  }
  EXPECT_EQ(refused, 300);
  // Malformed text goes no further than the client's parser; whatever parses is answered, never crashes sphd.
  const std::string text = slurp(std::string(SPH_CASES_DIR) + "/demo.yaml");
  for (int i = 0; i < 100; ++i) {
    std::string t = text;
    const int flips = 1 + int(rng() % 8);
    for (int k = 0; k < flips; ++k) t[rng() % t.size()] = "{}[]:,-0.9e#\n \"x"[rng() % 17];
    if (rng() % 4 == 0) t.resize(rng() % t.size());
    v1::CaseSpec c;
    try {
      c = caselib::parse_case(t);
    } catch (const caselib::CaseError&) {
      continue;
    }
    c.mutable_time()->set_end_time(std::min(c.time().end_time(), 0.01));
    grpc::Status s;
    const v1::Job j = submit(*stub, c, &s);
    if (s.ok()) {  // a mutation that left a valid case: it need not run
      grpc::ClientContext ctx;
      v1::CancelJobRequest req;
      req.set_id(j.id());
      v1::CancelJobResponse ignored;
      stub->CancelJob(&ctx, req, &ignored);
    }
    EXPECT_TRUE(s.ok() || s.error_code() == grpc::StatusCode::INVALID_ARGUMENT ||
                s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED)
        << s.error_message();
  }
  // Still serving, and a valid case still runs.
  const v1::Job ok = submit(*stub, demo(0.02));
  EXPECT_EQ(wait_for(*stub, ok.id(), [](const v1::Job& j) { return ended(j.state()); }).state(), v1::JOB_STATE_COMPLETED);
}

TEST(Sphd, TokenRequiredWhenConfigured) {
  const auto dir = work_dir("token");
  std::filesystem::create_directories(dir.parent_path());
  const auto token_file = dir.string() + ".token";
  std::ofstream(token_file) << "s3cret-token\n";
  std::filesystem::permissions(token_file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::replace);
  DaemonProcess d(dir, {"--cpu-threads", "1", "--token-file", token_file});
  auto stub = d.stub();
  grpc::Status s;
  submit(*stub, demo(0.02), &s);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  submit(*stub, demo(0.02), &s, "wrong");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  {
    grpc::ClientContext ctx;
    v1::ListJobsResponse resp;
    EXPECT_EQ(stub->ListJobs(&ctx, v1::ListJobsRequest(), &resp).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  }
  const v1::Job j = submit(*stub, demo(0.02), &s, "s3cret-token");
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_FALSE(j.id().empty());
  // Health checking needs no token (load balancers and systemd probes carry none).
  auto health = grpc::health::v1::Health::NewStub(d.channel());
  grpc::ClientContext ctx;
  grpc::health::v1::HealthCheckResponse h;
  ASSERT_TRUE(health->Check(&ctx, grpc::health::v1::HealthCheckRequest(), &h).ok());
  EXPECT_EQ(h.status(), grpc::health::v1::HealthCheckResponse::SERVING);
  grpc::ClientContext named;
  grpc::health::v1::HealthCheckRequest by_name;
  by_name.set_service("sph.v1.SimulationService");
  ASSERT_TRUE(health->Check(&named, by_name, &h).ok());
  EXPECT_EQ(h.status(), grpc::health::v1::HealthCheckResponse::SERVING);
}

TEST(Sphd, RefusalsCarryTheirStatusCodes) {
  DaemonProcess d(work_dir("refusals"), {"--cpu-threads", "1", "--max-queued", "2", "--max-particles", "5000",
                                         "--gpus", "0"});
  auto stub = d.stub();
  grpc::Status s;
  submit(*stub, demo(0.02, 0.02), &s);  // 6,518 particles
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_NE(s.error_message().find("5000"), std::string::npos);
  {
    grpc::ClientContext ctx;
    v1::SubmitCaseRequest req;
    *req.mutable_spec() = demo(0.02);
    req.set_device(v1::DEVICE_CUDA);
    v1::SubmitCaseResponse j;
    EXPECT_EQ(stub->SubmitCase(&ctx, req, &j).error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  }
  {
    grpc::ClientContext ctx;
    v1::SubmitCaseResponse j;
    EXPECT_EQ(stub->SubmitCase(&ctx, v1::SubmitCaseRequest(), &j).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  const v1::Job a = submit(*stub, demo(20));
  const v1::Job b = submit(*stub, demo(20));
  submit(*stub, demo(20), &s);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << "max_queued 2";
  {
    grpc::ClientContext ctx;
    v1::GetJobRequest req;
    req.set_id("nope");
    v1::GetJobResponse j;
    EXPECT_EQ(stub->GetJob(&ctx, req, &j).error_code(), grpc::StatusCode::NOT_FOUND);
  }
  grpc::Status ws;
  watch(*stub, "nope", 0, 0, &ws);
  EXPECT_EQ(ws.error_code(), grpc::StatusCode::NOT_FOUND);
  // A watcher open while the daemon stops is told UNAVAILABLE (and to come back), not left hanging.
  std::thread stopper([&] {
    std::this_thread::sleep_for(500ms);
    EXPECT_EQ(d.stop(), 0);
  });
  watch(*stub, a.id(), 0, 0, &ws);
  stopper.join();
  EXPECT_EQ(ws.error_code(), grpc::StatusCode::UNAVAILABLE) << ws.error_message();
  (void)b;
}

}  // namespace
}  // namespace sph::test
