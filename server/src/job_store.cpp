#include "sph/server/job_store.hpp"

#include <stdexcept>

namespace sph::server {
namespace {

// A prepared statement that finalizes itself; binds and reads by position.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("job store: ") + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(st_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& s) {
    sqlite3_bind_text(st_, i, s.data(), int(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind_blob(int i, const std::string& s) {
    sqlite3_bind_blob(st_, i, s.data(), int(s.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, long v) {
    sqlite3_bind_int64(st_, i, v);
    return *this;
  }
  // True while there is a row.
  bool step() {
    const int rc = sqlite3_step(st_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("job store: ") + sqlite3_errmsg(db_));
  }
  std::string blob(int col) const {
    const void* p = sqlite3_column_blob(st_, col);
    return p ? std::string(static_cast<const char*>(p), std::size_t(sqlite3_column_bytes(st_, col))) : std::string();
  }
  std::string text(int col) const {
    const unsigned char* p = sqlite3_column_text(st_, col);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }
  long integer(int col) const { return long(sqlite3_column_int64(st_, col)); }

 private:
  sqlite3* db_;
  sqlite3_stmt* st_ = nullptr;
};

v1::Job parse_job(const std::string& bytes) {
  v1::Job j;
  if (!j.ParseFromString(bytes)) throw std::runtime_error("job store: a stored job record does not parse");
  return j;
}

// A row of SELECT job, spec, device.
StoredJob parse_stored_job(const Statement& st) {
  StoredJob j;
  j.job = parse_job(st.blob(0));
  if (!j.spec.ParseFromString(st.blob(1)))
    throw std::runtime_error("job store: the case of " + j.job.id() + " does not parse");
  j.device = v1::Device(st.integer(2));
  return j;
}

}  // namespace

JobStore::JobStore(const std::filesystem::path& db_file) {
  if (sqlite3_open_v2(db_file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("job store: cannot open " + db_file.string() + ": " + why);
  }
  sqlite3_busy_timeout(db_, 5000);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=FULL");
  // `seq` orders submissions; `job` is the serialized sph.v1.Job, `spec` the CaseSpec it runs.
  exec(
      "CREATE TABLE IF NOT EXISTS jobs ("
      " seq INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT UNIQUE NOT NULL, sweep_id TEXT NOT NULL,"
      " state INTEGER NOT NULL, priority INTEGER NOT NULL, device INTEGER NOT NULL,"
      " job BLOB NOT NULL, spec BLOB NOT NULL)");
  // `owner` came after the first stores were written: add it to one that lacks it.
  {
    Statement cols(db_, "SELECT 1 FROM pragma_table_info('jobs') WHERE name = 'owner'");
    if (!cols.step()) exec("ALTER TABLE jobs ADD COLUMN owner TEXT NOT NULL DEFAULT ''");
  }
  exec("CREATE INDEX IF NOT EXISTS jobs_by_state ON jobs(state)");
  exec("CREATE INDEX IF NOT EXISTS jobs_by_sweep ON jobs(sweep_id)");
  exec(
      "CREATE TABLE IF NOT EXISTS sweeps (id TEXT PRIMARY KEY, study_error TEXT NOT NULL,"
      " study_parameter TEXT NOT NULL)");
}

JobStore::~JobStore() { sqlite3_close(db_); }

void JobStore::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error("job store: " + why + " in: " + sql);
  }
}

void JobStore::insert(const std::vector<StoredJob>& jobs, const std::optional<SweepRecord>& sweep) {
  std::lock_guard lock(mu_);
  exec("BEGIN IMMEDIATE");
  try {
    if (sweep) {
      Statement st(db_, "INSERT INTO sweeps (id, study_error, study_parameter) VALUES (?, ?, ?)");
      st.bind(1, sweep->id).bind(2, sweep->study_error).bind(3, sweep->study_parameter).step();
    }
    for (const auto& j : jobs) {
      Statement st(db_,
                   "INSERT INTO jobs (id, sweep_id, state, priority, device, job, spec, owner) VALUES (?,?,?,?,?,?,?,?)");
      st.bind(1, j.job.id()).bind(2, j.job.sweep_id()).bind(3, long(j.job.state())).bind(4, long(j.job.priority()));
      st.bind(5, long(j.device)).bind_blob(6, j.job.SerializeAsString()).bind_blob(7, j.spec.SerializeAsString());
      st.bind(8, j.job.owner());
      st.step();
    }
    exec("COMMIT");
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
}

void JobStore::update(const v1::Job& job) {
  std::lock_guard lock(mu_);
  Statement st(db_, "UPDATE jobs SET state = ?, job = ? WHERE id = ?");
  st.bind(1, long(job.state())).bind_blob(2, job.SerializeAsString()).bind(3, job.id()).step();
  if (sqlite3_changes(db_) != 1) throw std::runtime_error("job store: no job " + job.id() + " to update");
}

std::optional<StoredJob> JobStore::get(const std::string& id) {
  std::lock_guard lock(mu_);
  Statement st(db_, "SELECT job, spec, device FROM jobs WHERE id = ?");
  st.bind(1, id);
  if (!st.step()) return std::nullopt;
  return parse_stored_job(st);
}

std::vector<v1::Job> JobStore::list(const std::vector<v1::JobState>& states, const std::string& sweep_id, int limit,
                                    const std::optional<std::string>& owner) {
  std::lock_guard lock(mu_);
  std::string sql = "SELECT job FROM jobs WHERE 1";
  if (!sweep_id.empty()) sql += " AND sweep_id = ?1";
  if (owner) sql += " AND owner = ?2";
  if (!states.empty()) {
    sql += " AND state IN (";
    for (std::size_t i = 0; i < states.size(); ++i) sql += (i ? "," : "") + std::to_string(int(states[i]));
    sql += ")";
  }
  sql += " ORDER BY seq DESC LIMIT " + std::to_string(limit > 0 ? limit : 100);
  Statement st(db_, sql.c_str());
  if (!sweep_id.empty()) st.bind(1, sweep_id);
  if (owner) st.bind(2, *owner);
  std::vector<v1::Job> out;
  while (st.step()) out.push_back(parse_job(st.blob(0)));
  return out;
}

std::vector<QueuedJob> JobStore::queued() {
  std::lock_guard lock(mu_);
  Statement st(db_, "SELECT id, device FROM jobs WHERE state = ? ORDER BY priority DESC, seq ASC");
  st.bind(1, long(v1::JOB_STATE_QUEUED));
  std::vector<QueuedJob> out;
  while (st.step()) out.push_back({st.text(0), v1::Device(st.integer(1))});
  return out;
}

std::vector<v1::Job> JobStore::running() { return list({v1::JOB_STATE_RUNNING}, "", 1 << 30); }

std::optional<SweepRecord> JobStore::sweep(const std::string& id) {
  std::lock_guard lock(mu_);
  Statement st(db_, "SELECT id, study_error, study_parameter FROM sweeps WHERE id = ?");
  st.bind(1, id);
  if (!st.step()) return std::nullopt;
  return SweepRecord{st.text(0), st.text(1), st.text(2)};
}

std::vector<v1::Job> JobStore::sweep_jobs(const std::string& sweep_id) {
  std::lock_guard lock(mu_);
  Statement st(db_, "SELECT job FROM jobs WHERE sweep_id = ? ORDER BY seq ASC");
  st.bind(1, sweep_id);
  std::vector<v1::Job> out;
  while (st.step()) out.push_back(parse_job(st.blob(0)));
  return out;
}

long JobStore::active_count() {
  std::lock_guard lock(mu_);
  Statement st(db_, "SELECT COUNT(*) FROM jobs WHERE state IN (?, ?)");
  st.bind(1, long(v1::JOB_STATE_QUEUED)).bind(2, long(v1::JOB_STATE_RUNNING));
  st.step();
  return st.integer(0);
}

bool JobStore::id_exists(const std::string& id) {
  std::lock_guard lock(mu_);
  Statement a(db_, "SELECT 1 FROM jobs WHERE id = ?");
  a.bind(1, id);
  if (a.step()) return true;
  Statement b(db_, "SELECT 1 FROM sweeps WHERE id = ?");
  b.bind(1, id);
  return b.step();
}

}  // namespace sph::server
