#pragma once
// The durable job queue: every accepted job, its case, its state and its result, in SQLite
// (WAL, synchronous=FULL), so a daemon killed at any moment loses nothing it accepted
// (docs/operations.md). One connection behind a mutex; every call is one transaction.
#include <sqlite3.h>

#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sph/v1/service.pb.h"

namespace sph::server {

// A job as stored: its public record and the case it runs (overrides already applied).
struct StoredJob {
  v1::Job job;
  v1::CaseSpec spec;
  v1::Device device = v1::DEVICE_AUTO;
};

// A queued job as the scheduler scans the queue: no case parsed until the job is placed.
struct QueuedJob {
  std::string id;
  v1::Device device = v1::DEVICE_AUTO;
};

struct SweepRecord {
  std::string id;
  std::string study_error;
  std::string study_parameter;  // the one field a study varies; "" for a plain sweep
};

class JobStore {
 public:
  explicit JobStore(const std::filesystem::path& db_file);
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  // All of them or none (a sweep is accepted whole).
  void insert(const std::vector<StoredJob>& jobs, const std::optional<SweepRecord>& sweep = std::nullopt);
  // Rewrites a job's record (state, times, progress, result); the case is never changed.
  void update(const v1::Job& job);
  std::optional<StoredJob> get(const std::string& id);
  // Newest first; `owner` set: only that user's jobs.
  std::vector<v1::Job> list(const std::vector<v1::JobState>& states, const std::string& sweep_id, int limit,
                            const std::optional<std::string>& owner = std::nullopt);
  // The queue in the order it runs: priority high to low, then submission order.
  std::vector<QueuedJob> queued();
  // Jobs left RUNNING by a daemon that stopped without finishing them.
  std::vector<v1::Job> running();
  std::optional<SweepRecord> sweep(const std::string& id);
  std::vector<v1::Job> sweep_jobs(const std::string& sweep_id);  // in the sweep's order
  long active_count();  // queued + running
  bool id_exists(const std::string& id);

 private:
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::mutex mu_;
};

}  // namespace sph::server
