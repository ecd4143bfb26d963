#include "sph/server/worker_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <stdexcept>

namespace sph::server {
namespace {

static_assert(std::endian::native == std::endian::little, "the worker's files are little-endian, as the host");

void write_file_synced(const std::filesystem::path& path, const std::string& bytes) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(e));
    }
    done += std::size_t(n);
  }
  (void)::fsync(fd);
  ::close(fd);
  std::filesystem::rename(tmp, path);
}

std::optional<std::string> read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// live_frame.bin: "SPHW", then uint64 n, float64 time, uint32 flags (bit 0 ids, 1 density,
// 2 phases), uint32 0, then ids uint32[n], positions float64[3n], velocities float32[3n],
// density float32[n], pressure float32[n], kind int32[n], phase int32[n], each where present.
constexpr std::uint32_t kHasIds = 1, kHasDensity = 2, kHasPhase = 4;

template <class T>
void put_array(std::string& out, const std::vector<T>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T>
bool take_array(const std::string& in, std::size_t& at, std::size_t count, std::vector<T>& v) {
  const std::size_t bytes = count * sizeof(T);
  if (at + bytes > in.size()) return false;
  v.resize(count);
  std::memcpy(v.data(), in.data() + at, bytes);
  at += bytes;
  return true;
}

}  // namespace

void write_message_file(const std::filesystem::path& path, const google::protobuf::MessageLite& msg) {
  write_file_synced(path, msg.SerializeAsString());
}

bool read_message_file(const std::filesystem::path& path, google::protobuf::MessageLite& msg) {
  const auto bytes = read_whole(path);
  return bytes && msg.ParseFromString(*bytes);
}

void write_frame_file(const std::filesystem::path& path, const Frame& f) {
  const std::uint64_t n = f.n;
  const std::uint32_t flags = (f.id.size() == f.n && f.n ? kHasIds : 0) | (f.rho.size() == f.n && f.n ? kHasDensity : 0) |
                              (f.phase.size() == f.n && f.n ? kHasPhase : 0);
  std::string out = "SPHW";
  out.append(reinterpret_cast<const char*>(&n), 8);
  out.append(reinterpret_cast<const char*>(&f.time), 8);
  out.append(reinterpret_cast<const char*>(&flags), 4);
  out.append(4, '\0');
  if (flags & kHasIds) put_array(out, f.id);
  put_array(out, f.pos);
  put_array(out, f.vel);
  if (flags & kHasDensity) put_array(out, f.rho);
  put_array(out, f.pressure);
  put_array(out, f.kind);
  if (flags & kHasPhase) put_array(out, f.phase);
  write_file_synced(path, out);
}

std::optional<Frame> read_frame_file(const std::filesystem::path& path) {
  const auto bytes = read_whole(path);
  if (!bytes || bytes->size() < 28 || bytes->compare(0, 4, "SPHW") != 0) return std::nullopt;
  const std::string& in = *bytes;
  Frame f;
  std::uint64_t n = 0;
  std::uint32_t flags = 0;
  std::memcpy(&n, in.data() + 4, 8);
  std::memcpy(&f.time, in.data() + 12, 8);
  std::memcpy(&flags, in.data() + 20, 4);
  f.n = std::size_t(n);
  std::size_t at = 28;
  bool ok = true;
  if (flags & kHasIds) ok = ok && take_array(in, at, f.n, f.id);
  ok = ok && take_array(in, at, 3 * f.n, f.pos) && take_array(in, at, 3 * f.n, f.vel);
  if (flags & kHasDensity) ok = ok && take_array(in, at, f.n, f.rho);
  ok = ok && take_array(in, at, f.n, f.pressure) && take_array(in, at, f.n, f.kind);
  if (flags & kHasPhase) ok = ok && take_array(in, at, f.n, f.phase);
  if (!ok || at != in.size()) return std::nullopt;
  return f;
}

std::uint64_t whole_event_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t good = 0;
  v1::JobEvent e;
  while (const std::size_t bytes = read_event_record(in, e)) good += bytes;
  return good;
}

WorkerEventWriter::WorkerEventWriter(const std::filesystem::path& job_dir) : dir_(job_dir) {
  const std::filesystem::path file = dir_ / kWorkerEventsFile;
  // A worker before this one (a requeued job) may have died mid-record: go on after its last whole one.
  if (std::filesystem::exists(file)) {
    const std::uint64_t good = whole_event_bytes(file);
    if (std::filesystem::file_size(file) != good) std::filesystem::resize_file(file, good);
  }
  out_.open(file, std::ios::binary | std::ios::app);
  if (!out_) throw std::runtime_error("cannot append to " + file.string());
}

std::int64_t WorkerEventWriter::append(v1::JobEvent event) {
  const std::int64_t seq = next_++;
  event.set_sequence(seq);
  const std::string record = event_record(event);
  out_.write(record.data(), std::streamsize(record.size()));
  out_.flush();
  return seq;
}

void WorkerEventWriter::publish_frame(const Frame& f) { write_frame_file(dir_ / kLiveFrameFile, f); }

WorkerEventReader::WorkerEventReader(std::filesystem::path job_dir, std::uint64_t offset)
    : dir_(std::move(job_dir)), offset_(offset) {}

std::vector<v1::JobEvent> WorkerEventReader::read_new() {
  std::vector<v1::JobEvent> out;
  std::ifstream in(dir_ / kWorkerEventsFile, std::ios::binary);
  if (!in) return out;
  in.seekg(std::streamoff(offset_));
  for (;;) {
    v1::JobEvent e;
    const std::size_t bytes = read_event_record(in, e);  // 0 also for one still being written: taken next time
    if (bytes == 0) break;
    offset_ += bytes;
    out.push_back(std::move(e));
  }
  return out;
}

std::optional<Frame> WorkerEventReader::new_frame() {
  struct stat st {};
  if (::stat((dir_ / kLiveFrameFile).c_str(), &st) != 0) return std::nullopt;
  // Each frame is a new file (renamed over the old one): its inode and time tell it apart.
  const std::string stamp = std::to_string(st.st_ino) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
                            std::to_string(st.st_mtim.tv_nsec) + ":" + std::to_string(st.st_size);
  if (stamp == frame_stamp_) return std::nullopt;
  auto f = read_frame_file(dir_ / kLiveFrameFile);
  if (f) frame_stamp_ = stamp;
  return f;
}

}  // namespace sph::server
