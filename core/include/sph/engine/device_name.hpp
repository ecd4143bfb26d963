#pragma once
// The device a run asks for, by the name users type (sphctl --device, the benches' --device).
#include <stdexcept>
#include <string>
#include <string_view>

#include "sph/engine/solver.hpp"

namespace sph {

inline DeviceChoice device_choice_from_name(std::string_view name) {
  if (name == "auto") return DeviceChoice::kAuto;
  if (name == "cpu") return DeviceChoice::kCpu;
  if (name == "cuda") return DeviceChoice::kCuda;
  throw std::invalid_argument("device '" + std::string(name) + "': auto, cpu or cuda");
}

}  // namespace sph
