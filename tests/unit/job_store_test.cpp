// The job store: what goes in comes back after a reopen, the queue order, and a sweep that is
// accepted whole or not at all.
#include <gtest/gtest.h>

#include "sph/server/job_store.hpp"

namespace sph::server {
namespace {

std::filesystem::path fresh_db(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("sph_store_" + name + "_" + std::to_string(getpid()) + ".db");
  for (const char* ext : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + ext);
  return p;
}

StoredJob job(const std::string& id, int priority, v1::JobState state = v1::JOB_STATE_QUEUED) {
  StoredJob j;
  j.job.set_id(id);
  j.job.set_state(state);
  j.job.set_priority(priority);
  j.job.set_name("case_" + id);
  j.spec.set_name("case_" + id);
  j.spec.set_particle_spacing(0.01);
  j.device = v1::DEVICE_CPU;
  return j;
}

TEST(JobStore, WhatIsStoredSurvivesAReopen) {
  const auto db = fresh_db("reopen");
  {
    JobStore s(db);
    s.insert({job("a", 0)});
    v1::Job a = s.get("a")->job;
    a.set_state(v1::JOB_STATE_COMPLETED);
    a.mutable_result()->set_steps(42);
    s.update(a);
  }
  JobStore s(db);
  const auto a = s.get("a");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->job.state(), v1::JOB_STATE_COMPLETED);
  EXPECT_EQ(a->job.result().steps(), 42);
  EXPECT_EQ(a->spec.particle_spacing(), 0.01);
  EXPECT_EQ(a->device, v1::DEVICE_CPU);
  EXPECT_FALSE(s.get("b"));
}

TEST(JobStore, QueueRunsByPriorityThenSubmissionOrder) {
  JobStore s(fresh_db("order"));
  s.insert({job("low1", 0)});
  s.insert({job("high", 5)});
  s.insert({job("low2", 0)});
  s.insert({job("done", 9, v1::JOB_STATE_COMPLETED)});
  std::vector<std::string> ids;
  for (const auto& j : s.queued()) ids.push_back(j.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"high", "low1", "low2"}));
  EXPECT_EQ(s.active_count(), 3);
  EXPECT_EQ(s.list({v1::JOB_STATE_COMPLETED}, "", 0).size(), 1u);
  EXPECT_EQ(s.list({}, "", 2).size(), 2u) << "limit";
  EXPECT_EQ(s.list({}, "", 0).front().id(), "done") << "newest first";
}

TEST(JobStore, ASweepIsStoredWholeOrNotAtAll) {
  JobStore s(fresh_db("sweep"));
  s.insert({job("x", 0)});
  auto p1 = job("p1", 0), dup = job("x", 0);
  p1.job.set_sweep_id("s1");
  dup.job.set_sweep_id("s1");
  EXPECT_THROW(s.insert({p1, dup}, SweepRecord{"s1", "", ""}), std::runtime_error);
  EXPECT_FALSE(s.get("p1")) << "rolled back";
  EXPECT_FALSE(s.sweep("s1"));
  auto p2 = job("p2", 0);
  p2.job.set_sweep_id("s1");
  s.insert({p1, p2}, SweepRecord{"s1", "velocity_rel_l2", "particle_spacing"});
  ASSERT_TRUE(s.sweep("s1"));
  EXPECT_EQ(s.sweep("s1")->study_parameter, "particle_spacing");
  const auto jobs = s.sweep_jobs("s1");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].id(), "p1");
  EXPECT_TRUE(s.id_exists("s1"));
  EXPECT_TRUE(s.id_exists("p2"));
}

}  // namespace
}  // namespace sph::server
