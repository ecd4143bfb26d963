#include "sph/server/listen_address.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sph::server {

std::string why_cannot_listen(const std::string& listen) {
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos || colon + 1 == listen.size()) return "'" + listen + "' is not host:port";
  std::string host = listen.substr(0, colon);
  const std::string port = listen.substr(colon + 1);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.empty() ? nullptr : host.c_str(), port.c_str(), &hints, &found); rc != 0)
    return "'" + listen + "' is not an address with a port number (" + gai_strerror(rc) + ")";
  std::string why;
  for (addrinfo* a = found; a && why.empty(); a = a->ai_next) {
    const int s = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (s < 0) continue;
    const int yes = 1;  // as both servers set it: a port in TIME_WAIT is not "served"
    (void)setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (bind(s, a->ai_addr, a->ai_addrlen) != 0 || ::listen(s, 1) != 0) {
      const int e = errno;
      if (e == EADDRINUSE)
        why = "port " + port + " on " + host + " is already served by another process (another sphd?): stop it, or "
              "choose another port";
      else if (e == EADDRNOTAVAIL)
        why = host + " is not an address of this machine";
      else if (e == EACCES)
        why = "port " + port + " needs privileges this process lacks (ports under 1024)";
      else
        why = std::strerror(e);
    }
    close(s);
  }
  freeaddrinfo(found);
  return why;
}

}  // namespace sph::server
