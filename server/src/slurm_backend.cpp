#include "sph/server/slurm_backend.hpp"

#include <unistd.h>

#include <algorithm>
#include <deque>
#include <fstream>
#include <sstream>

#include "sph/server/job_runner.hpp"
#include "sph/server/subprocess.hpp"
#include "sph/server/wall_clock.hpp"
#include "sph/v1/worker.pb.h"

namespace sph::server {
namespace {

constexpr const char* kOffsetFile = "worker_events.offset";
constexpr const char* kScriptFile = "job.sbatch";
// A worker that exited by itself writes outcome.pb first; on a shared filesystem with
// attribute caching (NFS) the daemon may see the file this much later than Slurm's end.
constexpr double kOutcomeGraceS = 30;

std::uint64_t read_offset(const std::filesystem::path& dir) {
  std::ifstream in(dir / kOffsetFile);
  std::uint64_t v = 0;
  return in >> v ? v : 0;
}

void write_offset(const std::filesystem::path& dir, std::uint64_t v) {
  const auto tmp = dir / (std::string(kOffsetFile) + ".tmp");
  std::ofstream(tmp) << v << "\n";
  std::filesystem::rename(tmp, dir / kOffsetFile);
}

v1::JobResult cluster_failure(const std::string& message) { return failure_result("cluster", message); }

// The job's end in its record (state, time, result, files), then its final event: a watcher that
// sees the event finds the job ended.
void record_end(JobStore& store, JobEventLog& events, v1::Job& record, v1::JobState state, const v1::JobResult& result,
                const std::vector<std::string>& files) {
  record.set_state(state);
  *record.mutable_end_time() = timestamp_now();
  *record.mutable_result() = result;
  if (state == v1::JOB_STATE_COMPLETED) record.set_progress(1);
  record.clear_files();
  for (const auto& f : files) record.add_files(f);
  store.update(record);
  events.append_finished_once(record);
}

}  // namespace

void check_slurm(const SlurmSettings& s) {
  const CommandResult r = run_command({"sinfo", "-h", "-o", "%R"}, s.command_timeout_s);
  if (r.exit_code != 0)
    throw std::runtime_error("backend: slurm, but sinfo failed (is slurmctld up, and SLURM_CONF right?): " + r.message());
  if (!s.partition.empty()) {
    std::istringstream in(r.out);
    std::string p, all;
    bool found = false;
    while (in >> p) {
      found = found || p == s.partition;
      all += (all.empty() ? "" : ", ") + p;
    }
    if (!found)
      throw std::runtime_error("slurm_partition: '" + s.partition + "' is not a partition of this cluster (sinfo lists: " +
                               all + ")");
  }
  if (::access(s.worker_command.c_str(), X_OK) != 0)
    throw std::runtime_error("slurm_worker_command: '" + s.worker_command + "' is not an executable file");
}

SlurmBackend::SlurmBackend(JobStore& store, JobEventHub& hub, SlurmSettings settings, std::shared_ptr<spdlog::logger> log)
    : store_(store), hub_(hub), settings_(std::move(settings)), log_(std::move(log)) {}

SlurmBackend::~SlurmBackend() { shutdown(); }

SlurmBackend::Tracked SlurmBackend::track(const v1::Job& record) {
  Tracked t;
  t.record = record;
  t.events = hub_.open(record.id());
  t.reader = std::make_unique<WorkerEventReader>(dir_of(record.id()), read_offset(dir_of(record.id())));
  t.progress = record.progress();
  return t;
}

void SlurmBackend::start() {
  for (v1::Job j : store_.running()) {
    if (j.cluster_job().empty()) {
      // Left running by a daemon with the local backend: it goes to Slurm and resumes from its checkpoint.
      j.set_state(v1::JOB_STATE_QUEUED);
      store_.update(j);
      continue;
    }
    log_->info("job {}: following Slurm job {} again", j.id(), j.cluster_job());
    tracked_.emplace(j.id(), track(j));
  }
  for (const QueuedJob& q : store_.queued()) {
    auto j = store_.get(q.id);
    if (!j) continue;
    if (j->job.cluster_job().empty()) {
      maybe_submitted_.insert(q.id);
      continue;
    }
    log_->info("job {}: following Slurm job {} (pending) again", q.id, j->job.cluster_job());
    tracked_.emplace(q.id, track(j->job));
  }
  follower_ = std::thread([this] { follow_loop(); });
}

void SlurmBackend::wake() {
  {
    std::lock_guard lock(mu_);
    woken_ = true;
  }
  cv_.notify_all();
}

void SlurmBackend::follow_loop() {
  std::unique_lock lock(mu_);
  while (!stopping_) {
    lock.unlock();
    try {
      submit_queued();
      poll();
    } catch (const std::exception& e) {
      log_->error("following the Slurm jobs failed: {} (trying again)", e.what());
    }
    lock.lock();
    cv_.wait_for(lock, std::chrono::duration<double>(settings_.poll_interval_s), [&] { return woken_ || stopping_; });
    woken_ = false;
  }
}

void SlurmBackend::submit_queued() {
  for (const QueuedJob& q : store_.queued()) {
    std::optional<StoredJob> j;
    {
      std::lock_guard lock(mu_);
      if (stopping_) return;
      if (tracked_.count(q.id)) continue;
      j = store_.get(q.id);
      if (!j || j->job.state() != v1::JOB_STATE_QUEUED) continue;
      submitting_ = q.id;
      cancel_while_submitting_ = false;
    }
    submit(std::move(*j));
    std::lock_guard lock(mu_);
    submitting_.clear();
  }
}

void SlurmBackend::fail_queued(v1::Job record, const std::string& message) {
  auto events = hub_.open(record.id());
  events->append(log_event("error", message));
  record_end(store_, *events, record, v1::JOB_STATE_FAILED, cluster_failure(message), {});
  log_->warn("job {}: {}", record.id(), message);
}

void SlurmBackend::submit(StoredJob j) {
  v1::Job record = j.job;
  const std::string& id = record.id();
  const std::filesystem::path dir = dir_of(id);
  const bool automatic = j.device == v1::DEVICE_AUTO || j.device == v1::DEVICE_UNSPECIFIED;
  const bool gpu = j.device == v1::DEVICE_CUDA || (automatic && !settings_.gpu_gres.empty());
  SlurmRequest req;
  req.job_name = "sph-" + id;
  // What the submission asked (checked at admission), else the daemon's settings.
  const v1::ClusterRequest& asked = record.cluster();
  req.partition = asked.partition().empty() ? settings_.partition : asked.partition();
  req.account = asked.account().empty() ? settings_.account : asked.account();
  req.qos = asked.qos().empty() ? settings_.qos : asked.qos();
  req.time_limit = asked.time_limit().empty() ? settings_.time_limit : asked.time_limit();
  req.gres = gpu ? settings_.gpu_gres : "";
  req.cpus_per_task = gpu ? 1 : settings_.cpus_per_job;
  req.extra = settings_.sbatch_options;
  try {
    std::filesystem::create_directories(dir);
    // What an earlier attempt (a node that failed) left: its outcome and frame are not this run's.
    std::filesystem::remove(dir / kOutcomeFile);
    std::filesystem::remove(dir / kLiveFrameFile);
    v1::WorkerTask task;
    *task.mutable_job() = record;
    *task.mutable_spec() = j.spec;
    task.set_cuda(gpu);
    task.set_threads(req.cpus_per_task);
    task.set_checkpoint_interval_s(settings_.checkpoint_interval_s);
    task.set_progress_interval_s(settings_.progress_interval_s);
    task.set_max_run_time_s(settings_.max_run_time_s);
    write_message_file(dir / kTaskFile, task);
    std::ofstream(dir / kScriptFile) << sbatch_script(req, dir.string(), settings_.worker_command,
                                                       "sphd job " + id + " (" + record.name() + ")");
  } catch (const std::exception& e) {
    fail_queued(record, std::string("cannot prepare the job's folder for Slurm: ") + e.what());
    return;
  }

  std::string slurm_id;
  if (maybe_submitted_.erase(id)) {
    // A daemon stopped between sbatch and recording its answer: the job may be in Slurm already.
    const CommandResult q =
        run_command({"squeue", "--me", "-h", "--states=all", "--name=" + req.job_name, "-o", "%i"}, settings_.command_timeout_s);
    if (q.exit_code == 0) slurm_id = q.out.substr(0, q.out.find('\n'));
  }
  if (slurm_id.empty()) {
    const CommandResult r = run_command({"sbatch", "--parsable", (dir / kScriptFile).string()}, settings_.command_timeout_s);
    if (r.exit_code < 0 || slurm_error_is_transient(r.message())) {
      // No answer, or slurmctld down or busy: it may have been taken; ask by name next time.
      maybe_submitted_.insert(id);
      if (r.message() != sbatch_error_) log_->warn("job {}: sbatch: {}; trying again", id, r.message());
      sbatch_error_ = r.message();
      return;
    }
    const auto parsed = parse_sbatch_id(r.out);
    if (r.exit_code != 0 || !parsed) {
      fail_queued(record, "Slurm refused the job: " + r.message());
      return;
    }
    slurm_id = *parsed;
    sbatch_error_.clear();
  }
  record.set_cluster_job(slurm_id);
  record.set_device("slurm");
  store_.update(record);
  Tracked t = track(record);
  t.events->append(log_event("info", "handed to Slurm as job " + slurm_id + (req.partition.empty() ? "" : " in partition " + req.partition) +
                                         (gpu ? " with " + req.gres : " with " + std::to_string(req.cpus_per_task) + " CPU(s)")));
  log_->info("job {} ({}) handed to Slurm as job {}", id, record.name(), slurm_id);
  bool cancel_now = false;
  {
    std::lock_guard lock(mu_);
    t.cancel_requested = cancel_now = cancel_while_submitting_;
    tracked_.emplace(id, std::move(t));
  }
  if (cancel_now) run_command({"scancel", slurm_id}, settings_.command_timeout_s);
}

void SlurmBackend::poll() {
  std::vector<std::string> ids;
  {
    std::lock_guard lock(mu_);
    for (const auto& [id, t] : tracked_) ids.push_back(id);
  }
  if (ids.empty()) return;
  const CommandResult q = run_command({"squeue", "--me", "-h", "--states=all", "-o", kSqueueFormat}, settings_.command_timeout_s);
  const bool known = q.exit_code == 0;
  if (!known && q.message() != squeue_error_) {
    squeue_error_ = q.message();
    log_->warn("squeue failed: {}; the jobs' events are still relayed, their states wait for Slurm", squeue_error_);
  } else if (known && !squeue_error_.empty()) {
    squeue_error_.clear();
    log_->info("squeue answers again");
  }
  const auto slurm = parse_squeue(q.out);
  for (const auto& id : ids) {
    Tracked* t = nullptr;
    {
      std::lock_guard lock(mu_);
      auto it = tracked_.find(id);
      if (it == tracked_.end()) continue;
      t = &it->second;  // only this thread erases from tracked_
    }
    relay(*t);
    const auto s = slurm.find(t->record.cluster_job());
    settle(*t, known && s != slurm.end() ? &s->second : nullptr, known);
  }
}

void SlurmBackend::relay(Tracked& t) {
  v1::Job& record = t.record;
  std::vector<v1::JobEvent> events = t.reader->read_new();
  bool progressed = false;
  for (auto& e : events) {
    if (e.has_finished() || e.has_frame()) continue;  // the daemon writes its own
    if (e.has_progress() && e.progress().end_time() > 0) {
      std::lock_guard lock(mu_);
      t.progress = std::min(1.0, e.progress().time() / e.progress().end_time());
      progressed = true;
    }
    e.clear_sequence();
    t.events->append(std::move(e));
  }
  if (!events.empty()) write_offset(dir_of(record.id()), t.reader->offset());
  if (auto f = t.reader->new_frame()) t.events->publish_frame(*f);
  if (!events.empty() && record.state() == v1::JOB_STATE_QUEUED) {
    // The worker has started: the job runs, whatever squeue says yet.
    record.set_state(v1::JOB_STATE_RUNNING);
    if (!record.has_start_time()) *record.mutable_start_time() = timestamp_now();
    store_.update(record);
    t.last_saved = std::chrono::steady_clock::now();
  }
  if (progressed) {
    record.set_progress(t.progress);
    if (std::chrono::steady_clock::now() - t.last_saved > std::chrono::seconds(5)) {
      store_.update(record);
      t.last_saved = std::chrono::steady_clock::now();
    }
  }
}

std::string SlurmBackend::slurm_output_tail(const std::string& id, const std::string& slurm_id) const {
  std::ifstream in(dir_of(id) / ("slurm-" + slurm_id + ".out"));
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > 5) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : " | ") + l;
  return out;
}

void SlurmBackend::settle(Tracked& t, const SlurmJobState* slurm, bool known) {
  v1::Job& record = t.record;
  const std::string& id = record.id();
  const std::string& slurm_id = record.cluster_job();
  v1::WorkerOutcome outcome;
  const bool has_outcome = read_message_file(dir_of(id) / kOutcomeFile, outcome);
  if (has_outcome && (outcome.end() == v1::WorkerOutcome::END_COMPLETED || outcome.end() == v1::WorkerOutcome::END_FAILED)) {
    relay(t);  // the events the worker wrote before its outcome
    end_job(t, outcome.end() == v1::WorkerOutcome::END_COMPLETED ? v1::JOB_STATE_COMPLETED : v1::JOB_STATE_FAILED,
            outcome.result(), {outcome.files().begin(), outcome.files().end()});
    return;
  }
  if (!known) return;
  const std::string state = slurm ? slurm->state : "";
  if (slurm && !slurm_state_ended(state)) {
    t.ended_since.reset();
    if (state == "PENDING") {
      if (slurm_reason_never_runs(slurm->reason)) {
        run_command({"scancel", slurm_id}, settings_.command_timeout_s);
        end_job(t, v1::JOB_STATE_FAILED,
                cluster_failure("Slurm will not start job " + slurm_id + ": " + slurm->reason +
                                " (the partition, account or QOS does not allow what the job asks)"),
                {});
      }
      return;
    }
    const std::string device = "slurm:" + slurm->nodes;
    if (record.state() == v1::JOB_STATE_QUEUED || (record.device() != device && !slurm->nodes.empty())) {
      if (record.state() == v1::JOB_STATE_QUEUED) log_->info("job {}: Slurm job {} runs on {}", id, slurm_id, slurm->nodes);
      record.set_state(v1::JOB_STATE_RUNNING);
      if (!record.has_start_time()) *record.mutable_start_time() = timestamp_now();
      if (!slurm->nodes.empty()) record.set_device(device);
      store_.update(record);
    }
    return;
  }

  // Slurm says it ended (or has forgotten it) and the worker left no completed or failed outcome.
  relay(t);  // what the worker wrote before it stopped
  bool cancel_requested;
  {
    std::lock_guard lock(mu_);
    cancel_requested = t.cancel_requested;
  }
  const std::string how = slurm ? state + (slurm->reason.empty() || slurm->reason == "None" ? "" : " (" + slurm->reason + ")")
                                : "unknown (Slurm no longer lists it)";
  if (cancel_requested || state == "CANCELLED") {
    v1::JobResult r = has_outcome ? outcome.result() : v1::JobResult();
    r.set_status("cancelled");
    t.events->append(log_event("info", cancel_requested ? "cancelled (Slurm job " + slurm_id + " ended " + how + ")"
                                                        : "cancelled in Slurm (job " + slurm_id + ")"));
    end_job(t, v1::JOB_STATE_CANCELLED, r,
            has_outcome ? std::vector<std::string>(outcome.files().begin(), outcome.files().end()) : std::vector<std::string>{});
    return;
  }
  if (!has_outcome && (state == "COMPLETED" || state == "FAILED")) {
    // The worker ended by itself: its outcome may be on its way through the shared filesystem.
    if (!t.ended_since) t.ended_since = std::chrono::steady_clock::now();
    if (std::chrono::steady_clock::now() - *t.ended_since < std::chrono::duration<double>(kOutcomeGraceS)) return;
  }
  if ((!slurm || slurm_end_is_cluster_fault(state)) && record.requeues() < settings_.max_requeues) {
    const std::string text = "Slurm job " + slurm_id + " ended " + how + ": sent to Slurm again (attempt " +
                             std::to_string(record.requeues() + 2) + " of " + std::to_string(settings_.max_requeues + 1) +
                             "); it resumes from its last checkpoint";
    t.events->append(log_event("warn", text));
    log_->warn("job {}: {}", id, text);
    v1::Job again = record;
    again.set_requeues(again.requeues() + 1);
    again.clear_cluster_job();
    again.set_device("");
    again.set_state(v1::JOB_STATE_QUEUED);
    store_.update(again);
    std::lock_guard lock(mu_);
    tracked_.erase(again.id());  // `t` and `record` go with it
    woken_ = true;
    return;
  }
  std::string message = "Slurm job " + slurm_id + " ended " + how + " without a result";
  if (record.requeues() > 0) message += " after " + std::to_string(record.requeues()) + " requeue(s)";
  const std::string tail = slurm_output_tail(id, slurm_id);
  if (!tail.empty()) message += "; its output ends: " + tail;
  t.events->append(log_event("error", message));
  end_job(t, v1::JOB_STATE_FAILED, cluster_failure(message), {});
}

void SlurmBackend::end_job(Tracked& t, v1::JobState state, const v1::JobResult& result,
                           const std::vector<std::string>& files) {
  const std::string id = t.record.id(), slurm_id = t.record.cluster_job();
  record_end(store_, *t.events, t.record, state, result, files);
  std::error_code ec;
  std::filesystem::remove(dir_of(id) / kLiveFrameFile, ec);  // a copy of the last frame, which frames.h5 holds
  log_->info("job {} {} (Slurm job {})", id, v1::JobState_Name(state), slurm_id);
  std::lock_guard lock(mu_);
  tracked_.erase(id);
}

JobBackend::CancelResult SlurmBackend::cancel(const std::string& id) {
  std::unique_lock lock(mu_);
  if (auto it = tracked_.find(id); it != tracked_.end()) {
    it->second.cancel_requested = true;
    const std::string slurm_id = it->second.record.cluster_job();
    lock.unlock();
    const CommandResult r = run_command({"scancel", slurm_id}, settings_.command_timeout_s);
    if (r.exit_code != 0) log_->warn("job {}: scancel {} failed: {} (it is cancelled when Slurm answers)", id, slurm_id, r.message());
    wake();
    return CancelResult::kStopping;
  }
  if (submitting_ == id) {
    cancel_while_submitting_ = true;
    return CancelResult::kStopping;
  }
  const CancelResult r = cancel_queued(store_, hub_, id, lock);
  if (r == CancelResult::kCancelled) log_->info("job {} cancelled before it reached Slurm", id);
  return r;
}

std::optional<double> SlurmBackend::live_progress(const std::string& id) {
  std::lock_guard lock(mu_);
  auto it = tracked_.find(id);
  if (it == tracked_.end()) return std::nullopt;
  return it->second.progress;
}

void SlurmBackend::shutdown() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (follower_.joinable()) follower_.join();
}

}  // namespace sph::server
