#pragma once
// `sphctl completion bash`: a bash completion script made from the command line's own
// definition (CLI11), so it names every subcommand and option sphctl has, and no other.
#include <CLI/CLI.hpp>
#include <string>

namespace sph::cli {

std::string bash_completion(const CLI::App& app);

}  // namespace sph::cli
