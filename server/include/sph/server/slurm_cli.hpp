#pragma once
// Slurm's own command-line interface as sphd's Slurm backend uses it: the batch script it hands
// to sbatch, and what sbatch --parsable and squeue print, read back. Pure functions (the
// commands themselves run in slurm_backend.cpp).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sph::server {

// What sbatch is asked for, beyond the job's folder and the worker's command.
struct SlurmRequest {
  std::string job_name;      // sph-<job id>: how a restarted sphd finds a job it had submitted
  std::string partition, account, qos, time_limit;  // "" leaves each to the cluster's default
  std::string gres;          // e.g. "gpu:1" for a GPU job; "" for a CPU job
  int cpus_per_task = 1;
  std::vector<std::string> extra;  // further sbatch options, one per element, as given in the settings
};

// A POSIX shell script whose #SBATCH lines carry the request and whose one command runs
// `worker_command --worker JOB_DIR`; `sbatch FILE` runs it again by hand.
std::string sbatch_script(const SlurmRequest& req, const std::string& job_dir, const std::string& worker_command,
                          const std::string& comment);

// The job id of `sbatch --parsable`'s answer ("123" or "123;cluster"), or nullopt.
std::optional<std::string> parse_sbatch_id(const std::string& out);

// A Slurm job as squeue shows it.
struct SlurmJobState {
  std::string state;   // PENDING, RUNNING, COMPLETED, NODE_FAIL, ... (squeue's %T)
  std::string reason;  // why it waits or how it ended (%r): None, Resources, PartitionTimeLimit, ...
  std::string nodes;   // where it runs or ran (%N)
};
// The squeue format that parse_squeue reads.
inline constexpr const char* kSqueueFormat = "%i|%T|%r|%N";
std::map<std::string, SlurmJobState> parse_squeue(const std::string& out);

// A state in which the job will not run again.
bool slurm_state_ended(const std::string& state);
// An end that a node or the cluster caused, not the job: worth sending it again.
bool slurm_end_is_cluster_fault(const std::string& state);
// A reason a pending job will wait for forever (a limit it exceeds, an account it may not use).
bool slurm_reason_never_runs(const std::string& reason);

// An error of a Slurm command that says the controller could not be reached or was busy (worth
// trying again), not that it refused the request.
bool slurm_error_is_transient(const std::string& message);

// `s` quoted for a POSIX shell.
std::string shell_quote(const std::string& s);

}  // namespace sph::server
