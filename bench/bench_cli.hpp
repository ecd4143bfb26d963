#pragma once
// What the bench programs share on their command line: the --device argument (an unknown name
// is an error, not a silent CPU run), and a main that turns a bad argument or a run that cannot
// start (no GPU for --device cuda) into a message and exit 2 instead of an abort.
#include <cstdio>
#include <exception>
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

inline int guarded_main(int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 2;
  }
}

}  // namespace sph::bench
