#pragma once
// Why an address cannot be listened on, in words that name it: gRPC and cpp-httplib only say
// that a bind failed. Both servers are told not to share a port (SO_REUSEPORT off), so a second
// daemon on a served port fails to start instead of receiving half of the first one's clients.
#include <string>

namespace sph::server {

// Tries to bind a TCP socket to `listen` ("host:port", "[v6]:port") without SO_REUSEPORT and says
// why that fails: "port 50051 on 127.0.0.1 is already served by another process", "'foo' is not
// an address of this machine", … ; "" when the bind works (the cause lies elsewhere).
std::string why_cannot_listen(const std::string& listen);

}  // namespace sph::server
