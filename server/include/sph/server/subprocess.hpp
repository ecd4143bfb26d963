#pragma once
// A command run to its end with its output captured: how sphd speaks to a cluster's own tools
// (sbatch, squeue, scancel, sinfo). The child gets an empty signal mask (sphd blocks its stop
// signals in every thread) and no shell: arguments go as they are.
#include <string>
#include <vector>

namespace sph::server {

struct CommandResult {
  int exit_code = -1;  // -1: could not start it, or killed by a signal / the timeout
  std::string out, err;
  // "sbatch: error: ..." (its lines joined by "; ") or why it could not run: what a user is shown.
  std::string message() const;
};

CommandResult run_command(const std::vector<std::string>& argv, double timeout_s);

}  // namespace sph::server
