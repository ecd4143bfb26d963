#pragma once
// The service over HTTP, for browsers (which cannot speak native gRPC) and curl: a JSON API under
// /api/v1/ that mirrors sph.v1.SimulationService call for call, in protobuf's canonical JSON
// mapping, over the same JobService the gRPC server calls (docs/api.md lists the routes).
// WatchJob is a Server-Sent Events stream, resumable by sequence number (Last-Event-ID); files
// come as their bytes, frames in the binary layout of frame_encoding.hpp. The bearer token goes
// in `Authorization: Bearer`, as for gRPC. Beside the API it serves the dashboard's files (web/,
// built into one folder) at /, to anyone: they hold no data, and every call they make needs the
// token.
#include <spdlog/logger.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "sph/server/job_service.hpp"

namespace httplib {
class Server;
}

namespace sph::server {

// Bytes a request body may hold (a case with its lists is far smaller): larger is refused, 413.
inline constexpr std::size_t kMaxHttpBody = 8u << 20;
// Requests served at once; each open event stream holds one.
inline constexpr int kHttpThreads = 64;
// Particles a frame request may ask for, and how long a poll for the next live frame may wait.
inline constexpr long kMaxFrameParticles = 20'000'000;
inline constexpr double kMaxFrameWaitS = 60;

class HttpGateway {
 public:
  // `web_root`: the dashboard's built files ("": none, / answers 404). `tls_cert`, `tls_key`:
  // PEM files, both set: HTTPS (the gRPC port's certificate); else plain HTTP. Throws
  // std::runtime_error naming the setting.
  HttpGateway(JobService& service, std::shared_ptr<spdlog::logger> log, const std::string& web_root = "",
              const std::string& tls_cert = "", const std::string& tls_key = "");
  ~HttpGateway();
  HttpGateway(const HttpGateway&) = delete;
  HttpGateway& operator=(const HttpGateway&) = delete;

  // Binds "host:port" (port 0: any free one) and returns the port. Throws std::runtime_error
  // naming the address.
  int bind(const std::string& listen);
  // Serves on a thread of its own until stop().
  void start();
  void stop();

 private:
  void routes();
  void frame_routes();
  // The newest frame of `job_id` encoded for `max_particles`, made once and shared by every
  // poller that asks for it (twenty pages watching one job cost one encoding per frame).
  std::shared_ptr<const std::string> encoded_live_frame(const std::string& job_id, const HeldFrame& f,
                                                        std::size_t max_particles);
  struct EncodedFrame {
    std::int64_t sequence = 0;
    std::size_t max_particles = 0;
    std::shared_ptr<const std::string> bytes;
  };
  std::mutex encoded_mu_;
  std::map<std::string, EncodedFrame> encoded_;  // by job id: its newest frame's encoding
  JobService& service_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::atomic<bool> listening_ended_{false};  // the listening thread has returned
};

}  // namespace sph::server
