#pragma once
// sphctl's commands that talk to a daemon (sphd) over gRPC: submit, sweep, watch, list, show,
// cancel, fetch. Each returns the process exit code (docs/cli.md):
//   0 done (a watched job completed); 1 the job failed or was cancelled; 2 bad input (the
//   daemon said INVALID_ARGUMENT, or the command line); 3 internal error; 4 the daemon cannot be
//   reached or is shutting down; 5 the daemon refused (unknown job, wrong state, queue full,
//   case too large, bad or missing token).
#include <string>
#include <vector>

#include "sph/v1/service.pb.h"

#include "remote_options.hpp"

namespace sph::cli {

struct SubmitOptions {
  int priority = 0;
  v1::Device device = v1::DEVICE_AUTO;
  std::string label;
  bool watch = false;
  std::string fetch_dir;  // with watch: fetch the result files here at the end
  v1::ClusterRequest cluster;  // partition, account, QOS, time limit (a daemon with the Slurm backend)
};

struct WatchOptions {
  long frame_budget = 0;          // particles per frame; 0: no frames
  double frame_interval_s = 0;
  double reconnect_timeout_s = 120;  // how long to keep trying when the daemon goes away
};

int remote_submit(const RemoteOptions& r, const v1::CaseSpec& spec, const SubmitOptions& s, const WatchOptions& w);
// A sweep: the base case and its points (a grid of axes, or a list) as the request holds them.
int remote_sweep(const RemoteOptions& r, v1::SubmitSweepRequest req, bool watch);
int remote_watch(const RemoteOptions& r, const std::string& job_id, const WatchOptions& w);
int remote_list(const RemoteOptions& r, const std::vector<std::string>& states, const std::string& sweep_id, int limit);
int remote_show(const RemoteOptions& r, const std::string& id);  // a job, or a sweep (ids s...)
int remote_cancel(const RemoteOptions& r, const std::string& job_id);
int remote_fetch(const RemoteOptions& r, const std::string& job_id, const std::string& dir,
                 const std::vector<std::string>& names);

// A flow-pattern map of a sweep (regime_map.csv, regime_map.svg in `dir`): one point per job at
// its values of the fields `x_path` and `y_path` (default: the sweep's first two overrides),
// its axes named `x_label` and `y_label` (default: the sweep's own title of the field, e.g.
// "oil velocity (m/s)"), drawn over a published map's lines when `reference` names one (JSON,
// caselib::read_reference_map).
struct RegimeMapRequest {
  std::string sweep_id, x_path, y_path, x_label, y_label, dir;
  bool linear = false;
  std::string reference;
};
int remote_regime_map(const RemoteOptions& r, RegimeMapRequest m);

// A sweep file (docs/cli.md): `case:` (path, relative to the file), `grid:` or `points:`,
// optional `label`, `priority`, `device`, `study_error`. Throws caselib::CaseError.
v1::SubmitSweepRequest load_sweep_file(const std::string& path);
// `--vary PATH=V1,V2` options as the axes of a grid.
void add_vary_axes(v1::SubmitSweepRequest& req, const std::vector<std::string>& vary);

v1::Device parse_device(const std::string& s);  // auto, cpu, cuda

}  // namespace sph::cli
