// The files a cluster job's worker and the daemon that follows it share (worker_files.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sph/server/worker_files.hpp"

namespace sph::server {
namespace {

std::filesystem::path fresh_dir(const char* name) {
  const auto d = std::filesystem::temp_directory_path() / ("sph_worker_files_" + std::string(name) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

v1::JobEvent log_line(const std::string& text) {
  v1::JobEvent e;
  e.mutable_log()->set_text(text);
  return e;
}

TEST(WorkerFiles, AFrameComesBackBitForBit) {
  const auto d = fresh_dir("frame");
  Frame f;
  f.time = 0.125;
  f.n = 3;
  f.id = {4, 7, 9};
  f.pos = {0.1, 0.2, 0.0, 1e-9, -3.5, 0.0, 2.0, 2.0, 0.0};
  f.vel = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  f.rho = {1000, 999.5f, 1001};
  f.pressure = {0, -10, 25};
  f.kind = {0, 1, 1};
  f.phase = {0, 1, 0};
  write_frame_file(d / kLiveFrameFile, f);
  const auto g = read_frame_file(d / kLiveFrameFile);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->time, f.time);
  EXPECT_EQ(g->n, f.n);
  EXPECT_EQ(g->id, f.id);
  EXPECT_EQ(g->pos, f.pos);
  EXPECT_EQ(g->vel, f.vel);
  EXPECT_EQ(g->rho, f.rho);
  EXPECT_EQ(g->pressure, f.pressure);
  EXPECT_EQ(g->kind, f.kind);
  EXPECT_EQ(g->phase, f.phase);
  // One-phase frames carry no phase or id arrays, and come back without them.
  f.phase.clear();
  f.id.clear();
  write_frame_file(d / kLiveFrameFile, f);
  const auto h = read_frame_file(d / kLiveFrameFile);
  ASSERT_TRUE(h);
  EXPECT_TRUE(h->phase.empty());
  EXPECT_TRUE(h->id.empty());
  EXPECT_EQ(h->pos, f.pos);
  // A torn or foreign file is not a frame.
  std::ofstream(d / kLiveFrameFile, std::ios::binary | std::ios::trunc) << "SPHWxx";
  EXPECT_FALSE(read_frame_file(d / kLiveFrameFile));
}

TEST(WorkerFiles, TheReaderTakesEachEventOnceAndResumesAtItsOffset) {
  const auto d = fresh_dir("events");
  {
    WorkerEventWriter w(d);
    w.append(log_line("a"));
    w.append(log_line("b"));
  }
  WorkerEventReader r(d, 0);
  auto first = r.read_new();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[1].log().text(), "b");
  EXPECT_TRUE(r.read_new().empty());
  {
    WorkerEventWriter w(d);
    w.append(log_line("c"));
  }
  // A daemon restarted with the offset it had kept reads only what came after.
  WorkerEventReader again(d, r.offset());
  auto rest = again.read_new();
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].log().text(), "c");
}

TEST(WorkerFiles, ARecordCutShortIsDroppedAndTheNextWorkerAppendsAfterTheLastWholeOne) {
  const auto d = fresh_dir("torn");
  {
    WorkerEventWriter w(d);
    w.append(log_line("whole"));
  }
  const auto whole = std::filesystem::file_size(d / kWorkerEventsFile);
  {
    std::ofstream f(d / kWorkerEventsFile, std::ios::binary | std::ios::app);
    f.write("\x20\x00\x00\x00" "abc", 7);  // a length of 32 and 3 of its bytes: the node died here
  }
  WorkerEventReader r(d, 0);
  EXPECT_EQ(r.read_new().size(), 1u);
  EXPECT_EQ(r.offset(), whole);
  {
    WorkerEventWriter w(d);  // the job's next attempt
    w.append(log_line("next"));
  }
  auto rest = r.read_new();
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].log().text(), "next");
}

TEST(WorkerFiles, ANewFrameIsSeenOnceAfterEachReplacement) {
  const auto d = fresh_dir("newframe");
  WorkerEventReader r(d, 0);
  EXPECT_FALSE(r.new_frame());
  Frame f;
  f.n = 1;
  f.pos = {1, 2, 3};
  f.vel = {0, 0, 0};
  f.pressure = {0};
  f.kind = {1};
  WorkerEventWriter w(d);
  w.publish_frame(f);
  EXPECT_TRUE(r.new_frame());
  EXPECT_FALSE(r.new_frame());
  f.time = 1;
  w.publish_frame(f);
  auto g = r.new_frame();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->time, 1);
}

}  // namespace
}  // namespace sph::server
