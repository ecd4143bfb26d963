#pragma once
// The files a job's worker on a cluster node and the daemon that follows it share, in the job's
// folder on the shared filesystem:
//   task.pb            WorkerTask: the job, its case and where to run it (the daemon writes it)
//   worker_events.pb   the run's events, appended as they happen (the worker writes them): records of
//                      a 4-byte little-endian length and a serialized JobEvent, as events.pb
//   live_frame.bin     the run's newest frame, replaced whole at each frame (written aside, renamed)
//   outcome.pb         WorkerOutcome, once the run has ended (written aside, renamed)
// A file replaced by rename is never seen half-written; an event record cut short (a node that
// died mid-write) is dropped by the reader and by the next worker, which appends after the
// last whole record.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <google/protobuf/message_lite.h>

#include "sph/engine/solver.hpp"
#include "sph/server/job_events.hpp"

namespace sph::server {

inline constexpr const char* kTaskFile = "task.pb";
inline constexpr const char* kWorkerEventsFile = "worker_events.pb";
inline constexpr const char* kLiveFrameFile = "live_frame.bin";
inline constexpr const char* kOutcomeFile = "outcome.pb";

// `msg` to `path`: written beside it, flushed to the disk, renamed over it. Throws on failure.
void write_message_file(const std::filesystem::path& path, const google::protobuf::MessageLite& msg);
// False when `path` is missing or does not parse.
bool read_message_file(const std::filesystem::path& path, google::protobuf::MessageLite& msg);

// A frame, every array as it is (no subsampling, no rounding): the daemon hands it to its
// watchers as if the run were its own.
void write_frame_file(const std::filesystem::path& path, const Frame& f);
std::optional<Frame> read_frame_file(const std::filesystem::path& path);

// The worker's side: events to worker_events.pb, frames to live_frame.bin.
class WorkerEventWriter : public JobEventSink {
 public:
  explicit WorkerEventWriter(const std::filesystem::path& job_dir);
  std::int64_t append(v1::JobEvent event) override;
  void publish_frame(const Frame& f) override;

 private:
  std::filesystem::path dir_;
  std::ofstream out_;
  std::int64_t next_ = 1;
};

// The daemon's side: what the worker appended since the last call.
class WorkerEventReader {
 public:
  // `offset`: bytes of worker_events.pb already taken (kept by the caller across restarts).
  WorkerEventReader(std::filesystem::path job_dir, std::uint64_t offset);
  // The whole records after the offset, which moves past them.
  std::vector<v1::JobEvent> read_new();
  std::uint64_t offset() const { return offset_; }
  // The newest frame if live_frame.bin was replaced since the last call.
  std::optional<Frame> new_frame();

 private:
  std::filesystem::path dir_;
  std::uint64_t offset_;
  std::string frame_stamp_;
};

// Bytes of `file` that are whole event records from its start.
std::uint64_t whole_event_bytes(const std::filesystem::path& file);

}  // namespace sph::server
