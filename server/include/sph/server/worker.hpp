#pragma once
// sphd --worker JOB_DIR: one job of the cluster backend, run on the node a cluster scheduler gave
// it. Reads JOB_DIR/task.pb, runs the case (resuming from JOB_DIR/checkpoint.h5 when an earlier
// attempt left one), writes its events and frames for the daemon to follow and, at the end,
// JOB_DIR/outcome.pb (worker_files.hpp). SIGTERM or SIGINT (scancel, a time limit, preemption)
// stops the run within a step with a checkpoint.
#include <filesystem>

namespace sph::server {

// The exit status: 0 once outcome.pb is written (whatever the run's end), 2 when the task could
// not be read, 3 when the outcome could not be written.
int run_worker(const std::filesystem::path& job_dir);

}  // namespace sph::server
