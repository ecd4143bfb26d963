#pragma once
// The benches' --device argument: an unknown name is an error, not a silent CPU run.
#include <stdexcept>
#include <string>

#include "sph/engine/run.hpp"

namespace sph::bench {

inline DeviceChoice parse_device(const std::string& d) {
  if (d == "cpu") return DeviceChoice::kCpu;
  if (d == "cuda") return DeviceChoice::kCuda;
  if (d == "auto") return DeviceChoice::kAuto;
  throw std::invalid_argument("--device '" + d + "': cpu, cuda or auto");
}

}  // namespace sph::bench
