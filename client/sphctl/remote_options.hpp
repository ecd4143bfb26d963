#pragma once
// How sphctl reaches sphd: parsed in every build (a build without gRPC still accepts the flags,
// then says it has no daemon client).
#include <string>

namespace sph::cli {

struct RemoteOptions {
  std::string server;  // host:port
  std::string token;   // bearer token; "" none
  std::string tls_ca;  // PEM roots for TLS; "" plaintext (unless tls)
  bool tls = false;    // TLS with the system's roots
  bool json = false;
  bool plain = false;
};

}  // namespace sph::cli
