#pragma once
// Wall-clock instants as the API records them (Job.*_unix_s): seconds since 1970.
#include <chrono>

namespace sph::server {

inline double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace sph::server
