#include "sph/server/job_backend.hpp"

#include "sph/server/job_events.hpp"
#include "sph/server/job_store.hpp"
#include "sph/server/wall_clock.hpp"

namespace sph::server {

JobBackend::CancelResult cancel_queued(JobStore& store, JobEventHub& hub, const std::string& id,
                                       std::unique_lock<std::mutex>& lock) {
  auto j = store.get(id);
  if (!j) return JobBackend::CancelResult::kNotFound;
  if (j->job.state() != v1::JOB_STATE_QUEUED) return JobBackend::CancelResult::kAlreadyEnded;
  v1::Job record = j->job;
  record.set_state(v1::JOB_STATE_CANCELLED);
  *record.mutable_end_time() = timestamp_now();
  record.mutable_result()->set_status("cancelled");
  store.update(record);
  lock.unlock();
  hub.open(id)->append_finished_once(record);
  return JobBackend::CancelResult::kCancelled;
}

}  // namespace sph::server
