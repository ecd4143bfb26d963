#include "sph/server/job_service.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <random>
#include <regex>
#include <algorithm>
#include <cctype>
#include <sstream>
#include <thread>

#include "sph/io/frame_writer.hpp"
#include "sph/caselib/admission.hpp"
#include "sph/server/job_runner.hpp"
#include "sph/server/wall_clock.hpp"
#include "sph/caselib/case_file.hpp"
#include "sph/caselib/field_label.hpp"
#include "sph/caselib/study.hpp"

namespace sph::server {
namespace {


// INVALID_ARGUMENT's message: one line per bad field, "path = 'value': reason", the first
// kMaxErrorLines of them (each already clamped by CaseError), so the reply stays small.
constexpr std::size_t kMaxErrorLines = 50;
Refusal invalid(const caselib::CaseError& e, const std::string& where = "") {
  std::ostringstream m;
  m << (where.empty() ? "the case is not valid" : where + ": the case is not valid");
  const auto& errors = e.errors();
  for (std::size_t i = 0; i < errors.size() && i < kMaxErrorLines; ++i) m << "\n  " << errors[i].to_string();
  if (errors.size() > kMaxErrorLines) m << "\n  ... and " << errors.size() - kMaxErrorLines << " more";
  std::vector<FieldViolation> v;
  for (std::size_t i = 0; i < errors.size() && i < kMaxErrorLines; ++i) {
    const std::string field = where.empty() ? errors[i].path : where + (errors[i].path.empty() ? "" : "." + errors[i].path);
    v.emplace_back(field, errors[i].reason);
  }
  return bad_request(m.str(), v);
}

// Free text a request carries (labels), bounded so that a list of jobs stays small.
constexpr std::size_t kMaxLabelBytes = 256;
// Overrides of one sweep point, and points of one sweep before the queue limit is even asked.
constexpr int kMaxOverridesPerPoint = 64;

Refused check_label(const std::string& label) {
  if (label.size() <= kMaxLabelBytes) return std::nullopt;
  return bad_field("label: " + std::to_string(label.size()) + " bytes; at most " + std::to_string(kMaxLabelBytes));
}

bool ended(v1::JobState s) { return s == v1::JOB_STATE_COMPLETED || s == v1::JOB_STATE_FAILED || s == v1::JOB_STATE_CANCELLED; }

// A job about to be queued (its id and submission time are set under the submission lock).
StoredJob queued_job(v1::CaseSpec spec, const std::string& name, v1::Device device, const std::string& label,
                     int priority) {
  StoredJob j;
  for (const auto& ph : spec.phases()) j.job.add_phase_names(ph.name());
  if (spec.phases_size() == 0) j.job.add_phase_names(spec.fluid().name());
  j.spec = std::move(spec);
  j.device = device;
  j.job.set_state(v1::JOB_STATE_QUEUED);
  j.job.set_name(name);
  j.job.set_label(label);
  j.job.set_priority(priority);
  return j;
}

// Particles of one frame chunk: 50,000 × ~48 bytes stays well under gRPC's default 4 MiB message.
constexpr std::size_t kParticlesPerChunk = 50'000;
constexpr std::size_t kFileChunkBytes = 1 << 20;

}  // namespace

v1::FrameChunk frame_chunk(const Frame& f, std::size_t stride, std::size_t first, std::size_t count,
                           std::size_t total) {
  v1::FrameChunk c;
  c.set_time(f.time);
  c.set_total(std::int64_t(total));
  c.set_first(std::int64_t(first));
  for (std::size_t k = first; k < first + count; ++k) {
    const std::size_t i = k * stride;
    for (int d = 0; d < 3; ++d) {
      c.add_position(f.pos[3 * i + d]);
      c.add_velocity(f.vel[3 * i + d]);
    }
    c.add_pressure(f.pressure[i]);
    c.add_kind(f.kind[i]);
    if (!f.phase.empty()) c.add_phase(f.phase[i]);
  }
  c.set_last(first + count >= total);
  return c;
}

JobService::JobService(JobStore& store, JobEventHub& hub, JobBackend& backend, ServiceSettings settings,
                                     std::shared_ptr<spdlog::logger> log)
    : store_(store), hub_(hub), backend_(backend), settings_(std::move(settings)), log_(std::move(log)) {}

void JobService::begin_shutdown() {
  shutting_down_ = true;
  hub_.wake_all();
}

Refused JobService::authenticate(const std::string* authorization, Caller& who) const {
  if (shutting_down_) return refuse(RefusalCode::kUnavailable, "SHUTTING_DOWN", "sphd is shutting down; try again once it is back");
  if (!authorization && !settings_.access.open())
    return refuse(RefusalCode::kUnauthenticated, "TOKEN_MISSING", "this daemon needs a bearer token (authorization metadata)");
  const auto caller = settings_.access.authenticate(authorization ? *authorization : "");
  if (!caller) return refuse(RefusalCode::kUnauthenticated, "TOKEN_INVALID", "the bearer token is not valid");
  who = *caller;
  return std::nullopt;
}

std::optional<StoredJob> JobService::visible_job(const std::string& id, const Caller& who) {
  auto j = store_.get(id);
  if (!j || !who.may_see(j->job.owner())) return std::nullopt;
  return j;
}

Refusal JobService::not_found_job(const std::string& id) {
  return refuse(RefusalCode::kNotFound, "NOT_FOUND", "no job '" + caselib::clamp_echo(id, caselib::kMaxEchoedChars) + "'");
}

Refused JobService::check_device(v1::Device d) const {
  if (d == v1::DEVICE_CUDA && settings_.gpus == 0)
    return refuse(RefusalCode::kFailedPrecondition, "NO_GPU", "device: DEVICE_CUDA, but this daemon has no GPU to run on");
  if (!v1::Device_IsValid(d)) return bad_field("device: " + std::to_string(int(d)) + " is not a device");
  return std::nullopt;
}

Refused JobService::check_cluster(const v1::ClusterRequest& c) const {
  const std::pair<const char*, const std::string*> fields[] = {
      {"partition", &c.partition()}, {"account", &c.account()}, {"qos", &c.qos()}, {"time_limit", &c.time_limit()}};
  bool any = false;
  for (const auto& [name, value] : fields) any = any || !value->empty();
  if (!any) return std::nullopt;
  if (!settings_.cluster)
    return bad_field("cluster: this daemon runs jobs on its own machine (backend local); partition, account, qos and "
                     "time_limit need backend slurm");
  for (const auto& [name, value] : fields) {
    // What sbatch takes as one word: names (a partition list with commas), never an option.
    const bool ok = value->size() <= 64 && (value->empty() || (*value)[0] != '-') &&
                    std::all_of(value->begin(), value->end(), [](char ch) {
                      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.' ||
                             ch == ',' || ch == ':';
                    });
    if (!ok)
      return bad_field(std::string("cluster.") + name + ": '" + caselib::clamp_echo(*value, caselib::kMaxEchoedChars) +
                       "' is not a Slurm name (letters, digits, _ - . , : and at most 64 of them)");
  }
  static const std::regex time_limit(R"(^(UNLIMITED|INFINITE|\d+|\d+:\d{1,2}|\d+:\d{1,2}:\d{1,2}|\d+-\d+(:\d{1,2}(:\d{1,2})?)?)$)");
  if (!c.time_limit().empty() && !std::regex_match(c.time_limit(), time_limit))
    return bad_field("cluster.time_limit: '" + c.time_limit() +
                     "' is not a Slurm time (MINUTES, MM:SS, H:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS or UNLIMITED)");
  return std::nullopt;
}

std::string JobService::new_id(char prefix) {
  thread_local std::mt19937_64 rng{std::random_device{}()};
  for (;;) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%c%010llx", prefix, static_cast<unsigned long long>(rng() & 0xffffffffffULL));
    if (!store_.id_exists(buf)) return buf;
  }
}

Refused JobService::submit_case(const Caller& who, const v1::SubmitCaseRequest* req, v1::SubmitCaseResponse* out) {
  if (req->has_spec() && !req->case_text().empty()) return bad_field("case_text: give spec or case_text, not both");
  if (!req->has_spec() && req->case_text().empty()) return bad_field("spec: required (the case to run), or case_text");
  if (req->overrides_size() > kMaxOverridesPerPoint)
    return bad_field("overrides: " + std::to_string(req->overrides_size()) + "; at most " + std::to_string(kMaxOverridesPerPoint));
  if (auto s = check_device(req->device())) return s;
  if (auto s = check_label(req->label())) return s;
  if (auto s = check_cluster(req->cluster())) return s;
  caselib::AdmittedCase a;
  v1::CaseSpec spec;
  // A case file's text is parsed here, as sphctl parses a file: errors name lines and columns.
  caselib::CaseLocations where;
  try {
    spec = req->has_spec() ? req->spec() : caselib::parse_case(req->case_text(), &where);
    for (const auto& o : req->overrides()) {
      caselib::set_field(spec, o.path(), o.value());
      // An overridden field's value is not the file's: its errors name no line (as sphctl's).
      for (auto it = where.lower_bound(o.path()); it != where.end() && it->first.compare(0, o.path().size(), o.path()) == 0;)
        it = where.erase(it);
    }
    a = caselib::admit_case(spec, settings_.limits);
  } catch (const caselib::CaseError& e) {
    auto errors = e.errors();
    caselib::locate(errors, where);
    return invalid(caselib::CaseError(std::move(errors)));
  } catch (const caselib::CaseTooLarge& e) {
    return refuse(RefusalCode::kResourceExhausted, "CASE_TOO_LARGE", e.what());
  } catch (const std::bad_alloc&) {
    return refuse(RefusalCode::kResourceExhausted, "OUT_OF_MEMORY", "admitting the case ran out of memory");
  }
  if (req->validate_only()) {
    out->mutable_job()->set_name(a.config.name);
    return std::nullopt;
  }
  std::lock_guard lock(submit_mu_);
  if (store_.active_count() >= settings_.max_queued)
    return refuse(RefusalCode::kResourceExhausted, "QUEUE_FULL", "the queue is full (" + std::to_string(settings_.max_queued) +
                                                      " jobs queued or running; the daemon's max_queued)");
  StoredJob j = queued_job(std::move(a.spec), a.config.name, req->device(), req->label(), req->priority());
  j.job.set_owner(who.user);
  if (req->has_cluster()) *j.job.mutable_cluster() = req->cluster();
  j.job.set_id(new_id('j'));
  *j.job.mutable_submit_time() = timestamp_now();
  store_.insert({j});
  log_->info("job {} queued: {} ({} particles, priority {})", j.job.id(), a.config.name, a.particles, req->priority());
  backend_.wake();
  *out->mutable_job() = j.job;
  return std::nullopt;
}

Refused JobService::submit_sweep(const Caller& who, const v1::SubmitSweepRequest* req, v1::SubmitSweepResponse* out) {
  if (!req->has_base() && req->base_text().empty())
    return bad_field("base: required (the case the sweep varies), or base_text");
  if (auto s = check_device(req->device())) return s;
  if (auto s = check_label(req->label())) return s;
  if (auto s = check_cluster(req->cluster())) return s;
  // The number of points, from the request's sizes alone, before any is built.
  double count = req->has_grid() ? 1 : double(req->list().points_size());
  if (req->has_grid()) {
    if (req->grid().axes_size() > kMaxOverridesPerPoint)
      return bad_field("grid.axes: " + std::to_string(req->grid().axes_size()) +
                                                      " axes; at most " + std::to_string(kMaxOverridesPerPoint));
    for (const auto& axis : req->grid().axes()) count *= double(axis.values_size());
  }
  for (int k = 0; k < req->list().points_size(); ++k)
    if (req->list().points(k).overrides_size() > kMaxOverridesPerPoint)
      return bad_field("list.points[" + std::to_string(k) + "].overrides: at most " +
                                                      std::to_string(kMaxOverridesPerPoint));
  if (count > double(settings_.max_queued))
    return refuse(RefusalCode::kResourceExhausted, "SWEEP_TOO_LARGE", "the sweep has " + std::to_string(std::llround(std::min(count, 1e18))) +
                                                      " points; the daemon queues at most " +
                                                      std::to_string(settings_.max_queued) + " jobs (its max_queued)");
  // The points: a grid's product of axes, or the list as given.
  std::vector<std::vector<v1::Override>> points;
  if (req->has_grid()) {
    if (req->grid().axes_size() == 0) return bad_field("grid.axes: give at least one axis");
    points.push_back({});
    for (int a = 0; a < req->grid().axes_size(); ++a) {
      const auto& axis = req->grid().axes(a);
      if (axis.path().empty() || axis.values_size() == 0)
        return bad_field(
                      "grid.axes[" + std::to_string(a) + "]: needs a path and at least one value");
      std::vector<std::vector<v1::Override>> next;
      for (const auto& p : points)
        for (const auto& v : axis.values()) {
          auto q = p;
          v1::Override o;
          o.set_path(axis.path());
          o.set_value(v);
          q.push_back(o);
          next.push_back(std::move(q));
        }
      points = std::move(next);
      if (points.size() > std::size_t(settings_.max_queued)) break;
    }
  } else if (req->has_list()) {
    for (const auto& p : req->list().points()) points.emplace_back(p.overrides().begin(), p.overrides().end());
  }
  if (points.empty()) return bad_field("points: give a grid or a list of at least one point");
  if (points.size() > std::size_t(settings_.max_queued))
    return refuse(RefusalCode::kResourceExhausted, "SWEEP_TOO_LARGE", "the sweep has " + std::to_string(points.size()) +
                                                      " points; the daemon queues at most " +
                                                      std::to_string(settings_.max_queued));
  // A study compares one error across values of one field.
  std::string study_parameter;
  if (!req->study_error().empty()) {
    for (const auto& p : points) {
      if (p.size() != 1 || (!study_parameter.empty() && p[0].path() != study_parameter))
        return bad_field(
                      "study_error: a study varies exactly one field; these points vary several");
      study_parameter = p[0].path();
      try {
        (void)std::stod(p[0].value());
      } catch (const std::exception&) {
        return bad_field(
                      "study_error: the varied field's values must be numbers; '" + p[0].value() + "' is not");
      }
    }
  }
  // The base: a message, or a case file's text parsed here; then the overrides every point shares.
  v1::CaseSpec base;
  try {
    caselib::CaseLocations where;
    base = req->base_text().empty() ? req->base() : caselib::parse_case(req->base_text(), &where);
    for (const auto& o : req->base_overrides()) caselib::set_field(base, o.path(), o.value());
  } catch (const caselib::CaseError& e) {
    return invalid(e, "base");
  }
  // Every point is admitted before any is queued.
  std::vector<StoredJob> jobs;
  for (std::size_t k = 0; k < points.size(); ++k) {
    v1::CaseSpec point = base;
    const std::string where = "points[" + std::to_string(k) + "]";
    std::string name;
    try {
      for (const auto& o : points[k]) caselib::set_field(point, o.path(), o.value());
      auto admitted = caselib::admit_case(point, settings_.limits);
      name = admitted.config.name;
      point = std::move(admitted.spec);  // every expression worked out for this point
    } catch (const caselib::CaseError& e) {
      return invalid(e, where);
    } catch (const caselib::CaseTooLarge& e) {
      return refuse(RefusalCode::kResourceExhausted, "CASE_TOO_LARGE", where + ": " + e.what());
    } catch (const std::bad_alloc&) {
      return refuse(RefusalCode::kResourceExhausted, "OUT_OF_MEMORY", where + ": admitting the point ran out of memory");
    }
    StoredJob j = queued_job(std::move(point), name, req->device(), req->label(), req->priority());
    j.job.set_owner(who.user);
    if (req->has_cluster()) *j.job.mutable_cluster() = req->cluster();
    for (const auto& o : points[k]) *j.job.add_overrides() = o;
    jobs.push_back(std::move(j));
  }
  std::lock_guard lock(submit_mu_);
  if (store_.active_count() + long(jobs.size()) > settings_.max_queued)
    return refuse(RefusalCode::kResourceExhausted, "QUEUE_FULL", "the queue cannot take " + std::to_string(jobs.size()) +
                                                      " more jobs (max_queued " +
                                                      std::to_string(settings_.max_queued) + ")");
  SweepRecord sw{new_id('s'), req->study_error(), study_parameter};
  const auto now = timestamp_now();
  for (auto& j : jobs) {
    j.job.set_id(new_id('j'));
    j.job.set_sweep_id(sw.id);
    *j.job.mutable_submit_time() = now;
  }
  store_.insert(jobs, sw);
  log_->info("sweep {} queued: {} jobs", sw.id, jobs.size());
  backend_.wake();
  return sweep_of(sw.id, who, out->mutable_sweep());
}

void JobService::add_live_progress(v1::Job& j) {
  if (ended(j.state())) {  // the files as they are now: an operator may have removed the folder
    const auto present = result_files(settings_.jobs_dir / j.id());
    std::vector<std::string> kept;
    for (const auto& f : j.files())
      if (std::find(present.begin(), present.end(), f) != present.end()) kept.push_back(f);
    j.mutable_files()->Assign(kept.begin(), kept.end());
  }
  if (j.state() != v1::JOB_STATE_RUNNING) return;
  if (auto p = backend_.live_progress(j.id())) j.set_progress(*p);
  if (auto e = hub_.open(j.id())->last_progress()) *j.mutable_live() = *e;
}

std::optional<v1::Job> JobService::job_with_live_progress(const std::string& id) {
  auto j = store_.get(id);
  if (!j) return std::nullopt;
  add_live_progress(j->job);
  return j->job;
}

Refused JobService::get_job(const Caller& who, const v1::GetJobRequest* req, v1::GetJobResponse* out) {
  const auto stored = visible_job(req->id(), who);
  if (!stored) return not_found_job(req->id());
  auto j = job_with_live_progress(req->id());
  if (!j) return not_found_job(req->id());
  *out->mutable_job() = *j;
  *out->mutable_spec() = stored->spec;
  return std::nullopt;
}

Refused JobService::list_jobs(const Caller& who, const v1::ListJobsRequest* req, v1::ListJobsResponse* out) {
  std::vector<v1::JobState> states;
  for (int i = 0; i < req->states_size(); ++i) {
    const int s = req->states(i);
    if (!v1::JobState_IsValid(s) || s == v1::JOB_STATE_UNSPECIFIED)
      return bad_field("states[" + std::to_string(i) + "]: " + std::to_string(s) +
                                                      " is not a job state (QUEUED, RUNNING, COMPLETED, FAILED, CANCELLED)");
    states.push_back(v1::JobState(s));
  }
  if (req->limit() < 0 || req->limit() > 1000)
    return bad_field("limit: " + std::to_string(req->limit()) + " must be in [0, 1000] (0: 100)");
  if (req->sweep_id().size() > 64) return bad_field("sweep_id: not a sweep id");
  const auto owner = who.admin ? std::nullopt : std::optional<std::string>(who.user);
  for (auto& j : store_.list(states, req->sweep_id(), req->limit(), owner)) {
    add_live_progress(j);
    *out->add_jobs() = std::move(j);
  }
  return std::nullopt;
}

Refused JobService::sweep_of(const std::string& id, const Caller& who, v1::Sweep* out) {
  const auto rec = store_.sweep(id);
  const auto not_found = refuse(RefusalCode::kNotFound, "NOT_FOUND", "no sweep '" + caselib::clamp_echo(id, caselib::kMaxEchoedChars) + "'");
  if (!rec) return not_found;
  const auto jobs = store_.sweep_jobs(id);
  if (!jobs.empty() && !who.may_see(jobs[0].owner())) return not_found;
  out->set_id(id);
  out->set_study_error(rec->study_error);
  int completed = 0, failed = 0, ended = 0;
  std::vector<double> lx, ly;
  for (const auto& j : jobs) {
    out->add_job_ids(j.id());
    if (j.state() == v1::JOB_STATE_COMPLETED) ++completed;
    if (j.state() == v1::JOB_STATE_FAILED || j.state() == v1::JOB_STATE_CANCELLED) ++failed;
    if (j.state() == v1::JOB_STATE_COMPLETED || j.state() == v1::JOB_STATE_FAILED || j.state() == v1::JOB_STATE_CANCELLED) ++ended;
    if (!rec->study_error.empty() && j.state() == v1::JOB_STATE_COMPLETED && j.overrides_size() == 1) {
      const auto it = j.result().errors().find(rec->study_error);
      const double x = std::stod(j.overrides(0).value());
      if (it != j.result().errors().end() && it->second > 0 && x > 0) {
        lx.push_back(std::log(x));
        ly.push_back(std::log(it->second));
      }
    }
  }
  // The varied fields, named from the first point's case (the points differ only in them).
  std::vector<std::string> paths;
  for (const auto& j : jobs)
    for (const auto& o : j.overrides())
      if (std::find(paths.begin(), paths.end(), o.path()) == paths.end()) paths.push_back(o.path());
  if (!paths.empty())
    if (const auto first = store_.get(jobs[0].id()))
      for (const auto& p : paths) {
        auto* a = out->add_axes();
        a->set_path(p);
        a->set_label(caselib::field_label(first->spec, p));
      }
  out->set_completed(completed);
  out->set_failed(failed);
  out->set_total(int(jobs.size()));
  if (ended == int(jobs.size()) && lx.size() >= 2) out->set_observed_order(caselib::fit_slope(lx, ly));
  return std::nullopt;
}

Refused JobService::get_sweep(const Caller& who, const v1::GetSweepRequest* req, v1::GetSweepResponse* out) {
  return sweep_of(req->id(), who, out->mutable_sweep());
}

Refused JobService::cancel_job(const Caller& who, const v1::CancelJobRequest* req, v1::CancelJobResponse* out) {
  if (!visible_job(req->id(), who)) return not_found_job(req->id());
  switch (backend_.cancel(req->id())) {
    case JobBackend::CancelResult::kNotFound: return not_found_job(req->id());
    case JobBackend::CancelResult::kAlreadyEnded: {
      const auto j = store_.get(req->id());
      return refuse(RefusalCode::kFailedPrecondition, "JOB_ENDED",
                    "job " + req->id() + " has already ended (" + (j ? v1::JobState_Name(j->job.state()) : "?") + ")");
    }
    case JobBackend::CancelResult::kStopping:
      // A running job stops at its next step: wait a little so the answer usually says CANCELLED.
      for (int i = 0; i < 100; ++i) {
        const auto j = store_.get(req->id());
        if (j && j->job.state() != v1::JOB_STATE_RUNNING) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      break;
    case JobBackend::CancelResult::kCancelled: break;
  }
  log_->info("job {}: cancel asked", req->id());
  *out->mutable_job() = job_with_live_progress(req->id()).value_or(v1::Job{});
  return std::nullopt;
}

Refused JobService::watch_job(const Caller& who, const v1::WatchJobRequest* req, const EventSink& write,
                              const std::function<bool()>& gone) {
  const auto stored = visible_job(req->id(), who);
  if (!stored) return not_found_job(req->id());
  if (req->after_sequence() < 0 || req->frame_particle_budget() < 0 || !(req->frame_min_interval_s() >= 0) ||
      !(req->heartbeat_s() >= 0 && req->heartbeat_s() <= 3600))
    return bad_field(
                  "after_sequence, frame_particle_budget and frame_min_interval_s must be ≥ 0, heartbeat_s in [0, 3600]");
  // An ended job whose folder is gone (removed, as docs/operations.md allows) has no log to read:
  // its final event comes from the store.
  if (ended(stored->job.state()) && !std::filesystem::exists(settings_.jobs_dir / req->id() / "events.pb")) {
    v1::JobEvent e;
    e.set_sequence(req->after_sequence() + 1);
    *e.mutable_finished() = stored->job;
    write(e);
    return std::nullopt;
  }
  auto log = hub_.open(req->id());
  // A daemon killed between the store's commit of the end and the final event's write left a
  // log without it: the store says the job ended, so the event is written now.
  if (ended(stored->job.state())) log->append_finished_once(stored->job);
  std::int64_t after = req->after_sequence(), frame_after = req->after_sequence();
  const auto budget = std::size_t(req->frame_particle_budget());
  auto last_frame = std::chrono::steady_clock::now() - std::chrono::hours(1);
  const auto heartbeat = std::chrono::duration<double>(req->heartbeat_s() > 0 ? req->heartbeat_s() : 5.0);
  auto last_write = std::chrono::steady_clock::now();
  // The job as it stands, at once (a queued job is otherwise silent until it runs), then as a
  // heartbeat whenever nothing else has been written for `heartbeat`.
  auto send_status = [&] {
    v1::JobEvent e;
    e.set_sequence(after);
    *e.mutable_status() = job_with_live_progress(req->id()).value_or(stored->job);
    last_write = std::chrono::steady_clock::now();
    return write(e);
  };
  if (!send_status()) return refuse(RefusalCode::kCancelled, "CLIENT_GONE", "the watcher went away");
  for (;;) {
    if (gone()) return refuse(RefusalCode::kCancelled, "CLIENT_GONE", "the watcher went away");
    if (shutting_down_)
      return refuse(RefusalCode::kUnavailable, "SHUTTING_DOWN", "sphd is shutting down; watch again with after_sequence = " +
                                                 std::to_string(after) + " once it is back");
    auto batch = log->wait_after(after, frame_after, std::chrono::milliseconds(250));
    for (auto& e : batch.events) {
      const bool last = e.has_finished();
      if (!write(e)) return refuse(RefusalCode::kCancelled, "CLIENT_GONE", "the watcher went away");
      last_write = std::chrono::steady_clock::now();
      after = e.sequence();
      if (last) return std::nullopt;
    }
    if (batch.events.empty() && std::chrono::steady_clock::now() - last_write >= heartbeat && !send_status())
      return refuse(RefusalCode::kCancelled, "CLIENT_GONE", "the watcher went away");
    if (batch.finished && batch.events.empty()) return std::nullopt;  // resumed after the final event
    if (batch.frame) {
      frame_after = batch.frame->sequence;
      const auto now = std::chrono::steady_clock::now();
      if (budget > 0 && now - last_frame >= std::chrono::duration<double>(req->frame_min_interval_s())) {
        last_frame = now;
        const Frame& f = batch.frame->frame;
        const std::size_t stride = (f.n + budget - 1) / budget;
        const std::size_t total = stride > 0 ? (f.n + stride - 1) / stride : 0;
        for (std::size_t first = 0; first < total; first += kParticlesPerChunk) {
          v1::JobEvent e;
          e.set_sequence(batch.frame->sequence);
          *e.mutable_frame() = frame_chunk(f, stride, first, std::min(kParticlesPerChunk, total - first), total);
          e.mutable_frame()->set_frame(batch.frame->index);
          if (!write(e)) return refuse(RefusalCode::kCancelled, "CLIENT_GONE", "the watcher went away");
        }
      }
    }
  }
}

Refused JobService::fetch_file(const Caller& who, const v1::FetchFileRequest* req, const ChunkSink& write,
                               const std::function<bool()>& gone) {
  const auto j = visible_job(req->job_id(), who);
  if (!j) return not_found_job(req->job_id());
  const auto dir = settings_.jobs_dir / req->job_id();
  const auto files = result_files(dir);
  if (std::find(files.begin(), files.end(), req->name()) == files.end()) {
    std::string have;
    for (const auto& f : files) have += (have.empty() ? "" : ", ") + f;
    return refuse(RefusalCode::kNotFound, "NOT_FOUND", "name: job " + req->job_id() + " has no file '" +
                                             caselib::clamp_echo(req->name(), caselib::kMaxEchoedChars) +
                                             "'; it has: " + (have.empty() ? "none yet" : have));
  }
  // The engine is still writing these: a copy taken now may be torn. job.log is appended line
  // by line and is served at any time.
  if (!ended(j->job.state()) && req->name() != "job.log")
    return refuse(RefusalCode::kFailedPrecondition, "JOB_NOT_ENDED", "name: " + req->name() + " of job " + req->job_id() +
                                                       " is being written while the job is " +
                                                       v1::JobState_Name(j->job.state()) +
                                                       "; fetch it once the job has ended");
  // Opened without following a link, and served only if it is a regular file: between the
  // listing above and here the name could have been replaced by a link out of the folder.
  const int fd = ::open((dir / req->name()).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  struct stat st {};
  if (fd < 0 || ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    if (fd >= 0) ::close(fd);
    return refuse(RefusalCode::kNotFound, "NOT_FOUND", "name: job " + req->job_id() + " has no file '" + req->name() + "'");
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  const auto size = std::int64_t(st.st_size);
  if (req->offset() < 0 || req->offset() > size)
    return refuse(RefusalCode::kOutOfRange, "OFFSET_OUT_OF_RANGE", "offset: " + std::to_string(req->offset()) + " is outside the file (" +
                                                std::to_string(size) + " bytes)");
  std::string buf(kFileChunkBytes, '\0');
  std::int64_t offset = req->offset();
  do {
    const auto got = std::int64_t(std::max<ssize_t>(0, ::pread(fd, buf.data(), buf.size(), off_t(offset))));
    v1::FetchFileResponse c;
    c.set_offset(offset);
    c.set_data(buf.data(), std::size_t(got));
    c.set_total_size(size);
    offset += got;
    c.set_last(offset >= size || got == 0);
    if (!write(c)) return refuse(RefusalCode::kCancelled, "CLIENT_GONE", "the client went away");
    if (c.last()) break;
  } while (!gone());
  return std::nullopt;
}

Refused JobService::live_frame(const Caller& who, const std::string& id, std::int64_t after_sequence,
                               std::chrono::milliseconds wait, std::shared_ptr<const HeldFrame>& out, v1::JobState& state) {
  out.reset();
  const auto j = visible_job(id, who);
  if (!j) return not_found_job(id);
  state = j->job.state();
  if (state != v1::JOB_STATE_RUNNING) return std::nullopt;  // queued: none yet; ended: its frames are stored
  out = hub_.open(id)->wait_frame_after(after_sequence, wait);
  return std::nullopt;
}

Refused JobService::frames_file(const Caller& who, const std::string& id, std::string& h5_path) {
  const auto j = visible_job(id, who);
  if (!j) return not_found_job(id);
  if (!ended(j->job.state()))
    return refuse(RefusalCode::kFailedPrecondition, "JOB_NOT_ENDED", "job " + id + " is " + v1::JobState_Name(j->job.state()) +
                                                     ": its frames.h5 is being written; follow its live frame instead");
  h5_path = (settings_.jobs_dir / id / "frames.h5").string();
  const auto files = result_files(settings_.jobs_dir / id);  // a link is never read
  if (std::find(files.begin(), files.end(), "frames.h5") == files.end())
    return refuse(RefusalCode::kNotFound, "NOT_FOUND", "job " + id + " wrote no frames");
  return std::nullopt;
}

Refused JobService::stored_frames(const Caller& who, const std::string& id, std::vector<double>& times) {
  std::string path;
  if (auto r = frames_file(who, id, path)) return r;
  try {
    times = read_frame_times(path);
  } catch (const std::exception& e) {
    return refuse(RefusalCode::kNotFound, "NOT_FOUND", "job " + id + ": frames.h5 cannot be read (" + e.what() + ")");
  }
  return std::nullopt;
}

Refused JobService::stored_frame(const Caller& who, const std::string& id, std::int64_t index, Frame& out) {
  std::string path;
  if (auto r = frames_file(who, id, path)) return r;
  try {
    if (index < 0 || index > std::numeric_limits<int>::max()) throw std::out_of_range("negative or huge");
    out = read_frame(path, int(index));
  } catch (const std::out_of_range&) {
    std::vector<double> times;
    (void)stored_frames(who, id, times);
    return refuse(RefusalCode::kOutOfRange, "FRAME_OUT_OF_RANGE", "frame: " + std::to_string(index) + " is not in [0, " +
                                                  std::to_string(times.size()) + ") (job " + id + " stored " +
                                                  std::to_string(times.size()) + " frames)");
  } catch (const std::exception& e) {
    return refuse(RefusalCode::kNotFound, "NOT_FOUND", "job " + id + ": frame " + std::to_string(index) + " cannot be read (" + e.what() + ")");
  }
  return std::nullopt;
}

}  // namespace sph::server
