#include "sph/server/slurm_cli.hpp"

#include <algorithm>
#include <array>
#include <sstream>

namespace sph::server {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

std::string sbatch_script(const SlurmRequest& req, const std::string& job_dir, const std::string& worker_command,
                          const std::string& comment) {
  std::ostringstream s;
  s << "#!/bin/sh\n";
  s << "# " << comment << "\n";
  s << "# Written by sphd's Slurm backend; `sbatch` on this file runs the job again by hand.\n";
  // #SBATCH lines are read up to the first command and are not shell-expanded: no quoting.
  s << "#SBATCH --job-name=" << req.job_name << "\n";
  s << "#SBATCH --output=" << job_dir << "/slurm-%j.out\n";
  s << "#SBATCH --chdir=" << job_dir << "\n";
  // sphd decides what a failed node means for the job (it sends it again from its checkpoint).
  s << "#SBATCH --no-requeue\n";
  s << "#SBATCH --ntasks=1\n";
  s << "#SBATCH --cpus-per-task=" << std::max(1, req.cpus_per_task) << "\n";
  if (!req.gres.empty()) s << "#SBATCH --gres=" << req.gres << "\n";
  if (!req.partition.empty()) s << "#SBATCH --partition=" << req.partition << "\n";
  if (!req.account.empty()) s << "#SBATCH --account=" << req.account << "\n";
  if (!req.qos.empty()) s << "#SBATCH --qos=" << req.qos << "\n";
  if (!req.time_limit.empty()) s << "#SBATCH --time=" << req.time_limit << "\n";
  for (const auto& e : req.extra) s << "#SBATCH " << e << "\n";
  s << "exec " << shell_quote(worker_command) << " --worker " << shell_quote(job_dir) << "\n";
  return s.str();
}

std::optional<std::string> parse_sbatch_id(const std::string& out) {
  std::string first = out.substr(0, out.find('\n'));
  first = first.substr(0, first.find(';'));
  while (!first.empty() && (first.back() == '\r' || first.back() == ' ')) first.pop_back();
  if (first.empty() || !std::all_of(first.begin(), first.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return first;
}

std::map<std::string, SlurmJobState> parse_squeue(const std::string& out) {
  std::map<std::string, SlurmJobState> jobs;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    std::array<std::string, 4> f;
    std::size_t at = 0;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t bar = k + 1 < f.size() ? line.find('|', at) : std::string::npos;
      f[k] = line.substr(at, bar == std::string::npos ? std::string::npos : bar - at);
      if (bar == std::string::npos) break;
      at = bar + 1;
    }
    if (f[0].empty() || f[1].empty()) continue;
    jobs[f[0]] = {f[1], f[2], f[3]};
  }
  return jobs;
}

bool slurm_state_ended(const std::string& s) {
  static const char* ended[] = {"COMPLETED", "FAILED",  "CANCELLED",   "TIMEOUT",  "NODE_FAIL",   "PREEMPTED",
                                "BOOT_FAIL", "DEADLINE", "OUT_OF_MEMORY", "REVOKED", "SPECIAL_EXIT"};
  return std::any_of(std::begin(ended), std::end(ended), [&](const char* e) { return s == e; });
}

bool slurm_end_is_cluster_fault(const std::string& s) { return s == "NODE_FAIL" || s == "PREEMPTED" || s == "BOOT_FAIL"; }

bool slurm_reason_never_runs(const std::string& r) {
  static const char* never[] = {"PartitionTimeLimit", "PartitionNodeLimit", "BadConstraints", "InvalidAccount",
                                "InvalidQOS", "AccountNotAllowed", "QOSMaxWallDurationPerJobLimit",
                                "AssocMaxWallDurationPerJobLimit"};
  return std::any_of(std::begin(never), std::end(never), [&](const char* e) { return r == e; });
}

bool slurm_error_is_transient(const std::string& m) {
  static const char* transient[] = {"Unable to contact slurm controller", "Socket timed out", "temporarily unavailable",
                                    "Slurm temporarily unable", "Zero Bytes were transmitted", "Connection refused",
                                    "Communication connection failure"};
  return std::any_of(std::begin(transient), std::end(transient), [&](const char* t) { return m.find(t) != std::string::npos; });
}

}  // namespace sph::server
