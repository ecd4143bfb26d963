#include "sph/server/job_events.hpp"

#include <algorithm>
#include <cstring>

namespace sph::server {

// events.pb: records of a 4-byte little-endian length and a serialized JobEvent. A frame is
// recorded as its marker (number, index and time, no particles), which every watcher is sent,
// so numbering is contiguous and survives a restart. A record cut short by a kill is dropped
// on load.
JobEventLog::JobEventLog(std::filesystem::path file) : file_(std::move(file)) {
  std::filesystem::create_directories(file_.parent_path());
  std::int64_t good_bytes = 0;
  {
    std::ifstream in(file_, std::ios::binary);
    for (;;) {
      v1::JobEvent e;
      const std::size_t bytes = read_event_record(in, e);
      if (bytes == 0) break;
      good_bytes += std::int64_t(bytes);
      next_sequence_ = std::max(next_sequence_, e.sequence() + 1);
      if (e.has_frame()) frames_ = std::max(frames_, e.frame().frame() + 1);
      if (e.has_finished()) finished_ = true;
      if (e.has_progress()) last_progress_ = e.progress();
      events_.push_back(std::move(e));
    }
  }
  if (std::filesystem::exists(file_) && std::int64_t(std::filesystem::file_size(file_)) != good_bytes)
    std::filesystem::resize_file(file_, std::uintmax_t(good_bytes));
  out_.open(file_, std::ios::binary | std::ios::app);
}

v1::JobEvent log_event(const char* level, const std::string& text) {
  v1::JobEvent e;
  e.mutable_log()->set_level(level);
  e.mutable_log()->set_text(text);
  return e;
}

std::string event_record(const v1::JobEvent& e) {
  const std::string bytes = e.SerializeAsString();
  const std::uint32_t n = std::uint32_t(bytes.size());
  std::string record = {char(n & 0xff), char((n >> 8) & 0xff), char((n >> 16) & 0xff), char((n >> 24) & 0xff)};
  return record + bytes;
}

std::size_t read_event_record(std::istream& in, v1::JobEvent& e) {
  unsigned char len[4];
  if (!in.read(reinterpret_cast<char*>(len), 4)) return 0;
  const std::uint32_t n = len[0] | (len[1] << 8) | (len[2] << 16) | (std::uint32_t(len[3]) << 24);
  std::string buf(n, '\0');
  if (!in.read(buf.data(), n) || !e.ParseFromString(buf)) return 0;
  return 4 + std::size_t(n);
}

void JobEventLog::persist(const v1::JobEvent& e) {
  // One write per record, so that a reader never finds a length without its bytes for long.
  const std::string record = event_record(e);
  out_.write(record.data(), std::streamsize(record.size()));
  out_.flush();
}

std::int64_t JobEventLog::append(v1::JobEvent event) {
  std::int64_t seq;
  {
    std::lock_guard lock(mu_);
    seq = next_sequence_++;
    event.set_sequence(seq);
    persist(event);
    if (event.has_finished()) finished_ = true;
    if (event.has_progress()) last_progress_ = event.progress();
    events_.push_back(std::move(event));
  }
  cv_.notify_all();
  return seq;
}

std::int64_t JobEventLog::append_finished_once(const v1::Job& job) {
  std::int64_t seq;
  {
    std::lock_guard lock(mu_);
    if (finished_) {
      for (auto it = events_.rbegin(); it != events_.rend(); ++it)
        if (it->has_finished()) return it->sequence();
      return next_sequence_ - 1;
    }
    v1::JobEvent e;
    *e.mutable_finished() = job;
    seq = next_sequence_++;
    e.set_sequence(seq);
    persist(e);
    finished_ = true;
    events_.push_back(std::move(e));
  }
  cv_.notify_all();
  return seq;
}

void JobEventLog::publish_frame(const Frame& f) {
  std::unique_lock lock(mu_);
  const std::int64_t seq = next_sequence_++;
  const std::int64_t index = frames_++;
  v1::JobEvent marker;
  marker.set_sequence(seq);
  marker.mutable_frame()->set_frame(index);
  marker.mutable_frame()->set_time(f.time);
  persist(marker);
  events_.push_back(std::move(marker));  // every watcher learns of the frame, and numbers stay contiguous
  lock.unlock();
  // The copy, outside the lock: a memcpy of the arrays the frame writer has just written to
  // disk, far less than that write costs.
  auto held = std::make_shared<HeldFrame>();
  held->sequence = seq;
  held->index = index;
  held->frame = f;
  lock.lock();
  frame_ = std::move(held);
  lock.unlock();
  cv_.notify_all();
}

JobEventLog::Batch JobEventLog::wait_after(std::int64_t after, std::int64_t frame_after,
                                           std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  auto ready = [&] {
    return (!events_.empty() && events_.back().sequence() > after) || (frame_ && frame_->sequence > frame_after);
  };
  cv_.wait_for(lock, timeout, ready);
  Batch b;
  // Sequences in events_ increase, so the first one after `after` is found by bisection.
  auto it = std::upper_bound(events_.begin(), events_.end(), after,
                             [](std::int64_t a, const v1::JobEvent& e) { return a < e.sequence(); });
  b.events.assign(it, events_.end());
  if (frame_ && frame_->sequence > frame_after) b.frame = frame_;
  b.finished = finished_;
  return b;
}

bool JobEventLog::finished() const {
  std::lock_guard lock(mu_);
  return finished_;
}

std::int64_t JobEventLog::last_sequence() const {
  std::lock_guard lock(mu_);
  return next_sequence_ - 1;
}

std::shared_ptr<const HeldFrame> JobEventLog::wait_frame_after(std::int64_t after, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  cv_.wait_for(lock, timeout, [&] { return finished_ || (frame_ && frame_->sequence > after); });
  return frame_ && frame_->sequence > after ? frame_ : nullptr;
}

std::optional<v1::ProgressEvent> JobEventLog::last_progress() const {
  std::lock_guard lock(mu_);
  return last_progress_;
}

void JobEventLog::wake_all() { cv_.notify_all(); }

std::shared_ptr<JobEventLog> JobEventHub::open(const std::string& job_id) {
  std::lock_guard lock(mu_);
  auto& slot = logs_[job_id];
  if (auto p = slot.lock()) return p;
  auto p = std::make_shared<JobEventLog>(jobs_dir_ / job_id / "events.pb");
  slot = p;
  // Forget logs nobody holds any more.
  for (auto it = logs_.begin(); it != logs_.end();) it = it->second.expired() ? logs_.erase(it) : std::next(it);
  return p;
}

void JobEventHub::wake_all() {
  std::lock_guard lock(mu_);
  for (auto& [id, w] : logs_)
    if (auto p = w.lock()) p->wake_all();
}

}  // namespace sph::server
