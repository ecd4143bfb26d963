#pragma once
// The service over HTTP, for browsers (which cannot speak native gRPC) and curl: a JSON API under
// /api/v1/ that mirrors sph.v1.SimulationService call for call, in protobuf's canonical JSON
// mapping, over the same JobService the gRPC server calls (docs/api.md lists the routes).
// WatchJob is a Server-Sent Events stream, resumable by sequence number (Last-Event-ID); files
// come as their bytes. The bearer token goes in `Authorization: Bearer`, as for gRPC.
#include <spdlog/logger.h>

#include <memory>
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

class HttpGateway {
 public:
  HttpGateway(JobService& service, std::shared_ptr<spdlog::logger> log);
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
  JobService& service_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
};

}  // namespace sph::server
