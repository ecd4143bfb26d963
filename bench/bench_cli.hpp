#pragma once
// What the bench programs share: a main that turns a bad argument (an unknown --device name
// among them: sph::device_choice_from_name) or a run that cannot start (no GPU for --device cuda)
// into a message and exit 2 instead of an abort.
#include <cstdio>
#include <exception>

namespace sph::bench {

inline int guarded_main(int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 2;
  }
}

}  // namespace sph::bench
