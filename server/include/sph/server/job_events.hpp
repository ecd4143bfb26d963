#pragma once
// A job's event stream (WatchJob): progress, log lines, frame markers and the final result, each
// with a sequence number that increases by one per event, kept whole and appended to the job's
// events.pb so a watcher can resume from any number, even after the daemon restarted. A frame's
// particles are different: only the newest frame is held (in memory, whole, so that a watcher
// who comes between two frames sees one at once), and each watcher that asks for particles
// takes from it at its own pace, so a slow or gone watcher loses frames and never slows the run.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sph/engine/solver.hpp"
#include "sph/v1/service.pb.h"

namespace sph::server {

// The newest frame of a running job; its chunks all carry `sequence`.
struct HeldFrame {
  std::int64_t sequence = 0;
  std::int64_t index = 0;  // 0, 1, ... in output order
  Frame frame;
};

// A record of events.pb (and of a cluster worker's worker_events.pb): a 4-byte little-endian
// length, then a serialized JobEvent.
std::string event_record(const v1::JobEvent& e);
// The next whole record of `in` into `e`: its size in bytes, or 0 at the end or at a record cut
// short or unreadable (a kill mid-write).
std::size_t read_event_record(std::istream& in, v1::JobEvent& e);

// A log line as an event ("info", "warn" or "error").
v1::JobEvent log_event(const char* level, const std::string& text);

// Where a run's events go: the daemon's event log of the job, or, for a job on a cluster node,
// the files the daemon follows (worker_files.hpp).
class JobEventSink {
 public:
  virtual ~JobEventSink() = default;
  virtual std::int64_t append(v1::JobEvent event) = 0;
  virtual void publish_frame(const Frame& f) = 0;
};

class JobEventLog : public JobEventSink {
 public:
  // Loads what `file` already holds (a job that ran before a restart) and appends after it.
  explicit JobEventLog(std::filesystem::path file);

  // Assigns the next sequence number, persists, wakes the watchers. Returns the number.
  std::int64_t append(v1::JobEvent event) override;
  // The last event: the job with its result. Written once: a second call (the store said the
  // job ended before its runner wrote the event) returns the first one's number.
  std::int64_t append_finished_once(const v1::Job& job);
  // Holds `f` as the newest frame, in place of the one before.
  void publish_frame(const Frame& f) override;

  struct Batch {
    std::vector<v1::JobEvent> events;      // sequence > after, in order
    std::shared_ptr<const HeldFrame> frame;  // the newest frame if its sequence > frame_after
    bool finished = false;                 // the final event is in `events` (or was before)
  };
  // Waits up to `timeout` for anything new after `after` (events) or `frame_after` (frames).
  Batch wait_after(std::int64_t after, std::int64_t frame_after, std::chrono::milliseconds timeout);
  bool finished() const;
  std::int64_t last_sequence() const;

  // The newest frame once its sequence is > `after`; nullptr after `timeout` or once the job ended.
  std::shared_ptr<const HeldFrame> wait_frame_after(std::int64_t after, std::chrono::milliseconds timeout);
  // The newest progress event of the log, if it has one.
  std::optional<v1::ProgressEvent> last_progress() const;
  // Wakes every waiting watcher (the daemon is shutting down).
  void wake_all();

 private:
  void persist(const v1::JobEvent& e);
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::filesystem::path file_;
  std::ofstream out_;
  std::vector<v1::JobEvent> events_;
  std::shared_ptr<const HeldFrame> frame_;
  std::int64_t next_sequence_ = 1;
  std::int64_t frames_ = 0;
  std::optional<v1::ProgressEvent> last_progress_;
  bool finished_ = false;
};

// The event logs of all jobs, opened on first use; a log stays open while anyone holds it.
class JobEventHub {
 public:
  explicit JobEventHub(std::filesystem::path jobs_dir) : jobs_dir_(std::move(jobs_dir)) {}
  std::shared_ptr<JobEventLog> open(const std::string& job_id);
  void wake_all();

 private:
  std::filesystem::path jobs_dir_;
  std::mutex mu_;
  std::map<std::string, std::weak_ptr<JobEventLog>> logs_;
};

}  // namespace sph::server
