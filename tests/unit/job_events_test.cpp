// A job's event log: numbering, resumption from any sequence, persistence across a reopen (a
// restarted daemon), a record cut short by a kill, and only the newest frame held.
#include <gtest/gtest.h>

#include <fstream>

#include "sph/server/job_events.hpp"

namespace sph::server {
namespace {

std::filesystem::path fresh_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("sph_events_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir / "events.pb";
}

v1::JobEvent log_event(const std::string& text) {
  v1::JobEvent e;
  e.mutable_log()->set_level("info");
  e.mutable_log()->set_text(text);
  return e;
}

Frame small_frame(double t) {
  Frame f;
  f.time = t;
  f.n = 2;
  f.pos = {0, 0, 0, 1, 0, 0};
  f.vel.assign(6, 0.f);
  f.rho.assign(2, 1000.f);
  f.pressure.assign(2, 0.f);
  f.kind = {0, 1};
  return f;
}

TEST(JobEventLog, NumbersEventsAndResumesAfterAnyOfThem) {
  JobEventLog log(fresh_file("numbers"));
  EXPECT_EQ(log.append(log_event("a")), 1);
  EXPECT_EQ(log.append(log_event("b")), 2);
  EXPECT_EQ(log.append(log_event("c")), 3);
  const auto all = log.wait_after(0, 0, std::chrono::milliseconds(0));
  ASSERT_EQ(all.events.size(), 3u);
  const auto tail = log.wait_after(1, 1, std::chrono::milliseconds(0));
  ASSERT_EQ(tail.events.size(), 2u);
  EXPECT_EQ(tail.events[0].log().text(), "b");
  EXPECT_TRUE(log.wait_after(3, 3, std::chrono::milliseconds(10)).events.empty());
  EXPECT_FALSE(all.finished);
}

TEST(JobEventLog, ReopenedLogKeepsEventsAndNumbering) {
  const auto file = fresh_file("reopen");
  {
    JobEventLog log(file);
    log.append(log_event("before"));
    log.publish_frame(small_frame(0.1));  // its particles are not persisted: only its marker
    log.append(log_event("after"));
  }
  JobEventLog log(file);
  EXPECT_EQ(log.last_sequence(), 3);
  EXPECT_EQ(log.append(log_event("restarted")), 4);
  const auto b = log.wait_after(0, 0, std::chrono::milliseconds(0));
  ASSERT_EQ(b.events.size(), 4u) << "the frame's marker is an event like the others";
  EXPECT_EQ(b.events[1].frame().frame(), 0);
  EXPECT_EQ(b.events[1].frame().time(), 0.1);
  EXPECT_EQ(b.events[1].frame().total(), 0) << "a marker holds no particles";
  EXPECT_EQ(b.events[3].log().text(), "restarted");
  EXPECT_FALSE(b.frame);
}

TEST(JobEventLog, ARecordCutShortByAKillIsDropped) {
  const auto file = fresh_file("torn");
  {
    JobEventLog log(file);
    log.append(log_event("whole"));
    log.append(log_event("torn"));
  }
  std::filesystem::resize_file(file, std::filesystem::file_size(file) - 3);
  JobEventLog log(file);
  EXPECT_EQ(log.last_sequence(), 1);
  EXPECT_EQ(log.append(log_event("next")), 2);
  JobEventLog again(file);
  const auto b = again.wait_after(0, 0, std::chrono::milliseconds(0));
  ASSERT_EQ(b.events.size(), 2u);
  EXPECT_EQ(b.events[1].log().text(), "next");
}

TEST(JobEventLog, OnlyTheNewestFrameIsHeld) {
  JobEventLog log(fresh_file("frames"));
  EXPECT_FALSE(log.wait_after(0, 0, std::chrono::milliseconds(0)).frame);
  log.publish_frame(small_frame(0.1));
  log.publish_frame(small_frame(0.2));
  log.publish_frame(small_frame(0.3));
  const auto b = log.wait_after(0, 0, std::chrono::milliseconds(0));
  ASSERT_TRUE(b.frame);
  EXPECT_EQ(b.frame->frame.time, 0.3) << "only the newest";
  EXPECT_EQ(b.frame->index, 2);
  EXPECT_FALSE(log.wait_after(b.frame->sequence, b.frame->sequence, std::chrono::milliseconds(0)).frame);
  EXPECT_FALSE(log.wait_frame_after(b.frame->sequence, std::chrono::milliseconds(0)));
  const auto f = log.wait_frame_after(0, std::chrono::milliseconds(0));
  ASSERT_TRUE(f);
  EXPECT_EQ(f->sequence, b.frame->sequence) << "a poller gets the same frame a watcher does";
}

TEST(JobEventLog, TheFinalEventMarksTheLogFinished) {
  JobEventLog log(fresh_file("finished"));
  v1::JobEvent fin;
  fin.mutable_finished()->set_id("j1");
  log.append(std::move(fin));
  EXPECT_TRUE(log.finished());
  EXPECT_TRUE(log.wait_after(0, 0, std::chrono::milliseconds(0)).finished);
}

}  // namespace
}  // namespace sph::server
