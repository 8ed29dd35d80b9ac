#include "adaptive_bt/experience/sqlite_experience_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "adaptive_bt/core/basic_types.h"

namespace adaptive_bt
{
namespace
{
// One prepared statement, finalized on scope exit.
class Statement
{
public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path)
  {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw ExperienceStoreError("experience store " + path + ": cannot prepare '" + sql + "': " + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, int64_t v)
  {
    check(sqlite3_bind_int64(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, double v)
  {
    check(sqlite3_bind_double(stmt_, i, v));
    return *this;
  }
  Statement& bind(int i, const std::string& v)
  {
    check(sqlite3_bind_text(stmt_, i, v.data(), int(v.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bindBlob(int i, const void* data, size_t size)
  {
    // A null pointer would bind SQL NULL; an empty vector is an empty blob.
    static const char kEmpty = 0;
    check(sqlite3_bind_blob(stmt_, i, size ? data : &kEmpty, int(size), SQLITE_TRANSIENT));
    return *this;
  }
  /// True while rows come; throws on an error.
  bool step()
  {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW)
      return true;
    if (rc == SQLITE_DONE)
      return false;
    throw ExperienceStoreError("experience store " + path_ + ": " + sqlite3_errmsg(db_));
  }
  void run()
  {
    while (step())
    {
    }
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  void reset()
  {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  int64_t int64(int col) const { return sqlite3_column_int64(stmt_, col); }
  double real(int col) const { return sqlite3_column_double(stmt_, col); }
  std::string text(int col) const
  {
    const unsigned char* t = sqlite3_column_text(stmt_, col);
    return t ? std::string(reinterpret_cast<const char*>(t)) : std::string();
  }
  std::vector<double> doubles(int col) const
  {
    const void* blob = sqlite3_column_blob(stmt_, col);
    const int bytes = sqlite3_column_bytes(stmt_, col);
    std::vector<double> v(size_t(bytes) / sizeof(double));
    if (!v.empty())
      std::memcpy(v.data(), blob, v.size() * sizeof(double));
    return v;
  }

private:
  void check(int rc)
  {
    if (rc != SQLITE_OK)
      throw ExperienceStoreError("experience store " + path_ + ": cannot bind a value: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  const std::string& path_;
};

const char* const kSchema = R"SQL(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE tasks(task TEXT PRIMARY KEY, state_bin_width REAL NOT NULL, joint_names TEXT NOT NULL);
CREATE TABLE trials(id INTEGER PRIMARY KEY, run TEXT NOT NULL, task TEXT NOT NULL, ablation TEXT NOT NULL,
                    device_instance TEXT NOT NULL, seed INTEGER NOT NULL, trial_index INTEGER NOT NULL,
                    started_utc TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));
CREATE TABLE trial_results(trial_id INTEGER PRIMARY KEY REFERENCES trials(id), success INTEGER NOT NULL,
                           reason TEXT NOT NULL, counted_attempts INTEGER NOT NULL, duration_s REAL NOT NULL);
CREATE TABLE state_offsets(trial_id INTEGER PRIMARY KEY REFERENCES trials(id), offset REAL NOT NULL);
CREATE TABLE attempts(id INTEGER PRIMARY KEY, trial_id INTEGER NOT NULL REFERENCES trials(id),
                      attempt_index INTEGER NOT NULL, task TEXT NOT NULL, strategy TEXT NOT NULL,
                      parameter REAL NOT NULL, params TEXT NOT NULL, start_state REAL NOT NULL,
                      end_state REAL NOT NULL, outcome TEXT NOT NULL, ended_by TEXT NOT NULL,
                      reason TEXT NOT NULL, cause TEXT NOT NULL, started_at_s REAL NOT NULL,
                      duration_s REAL NOT NULL, sample_count INTEGER NOT NULL);
CREATE INDEX attempts_by_task_strategy ON attempts(task, strategy, trial_id);
CREATE INDEX attempts_by_trial ON attempts(trial_id, attempt_index);
CREATE TABLE attempt_accounting(attempt_id INTEGER PRIMARY KEY REFERENCES attempts(id), counted INTEGER NOT NULL);
CREATE TABLE samples(attempt_id INTEGER NOT NULL, seq INTEGER NOT NULL, t_s REAL NOT NULL, state REAL NOT NULL,
                     effort BLOB NOT NULL, PRIMARY KEY(attempt_id, seq)) WITHOUT ROWID;
CREATE TABLE effort_bins(attempt_id INTEGER NOT NULL, bin INTEGER NOT NULL, samples INTEGER NOT NULL,
                         max_abs_effort BLOB NOT NULL, PRIMARY KEY(attempt_id, bin)) WITHOUT ROWID;
)SQL";

struct BinMax
{
  std::vector<double> max_abs;
  uint64_t samples = 0;

  void merge(const std::vector<double>& other, uint64_t n)
  {
    if (max_abs.size() < other.size())
      max_abs.resize(other.size(), 0.0);
    for (size_t i = 0; i < other.size(); ++i)
      if (other[i] > max_abs[i])  // NaN never wins
        max_abs[i] = other[i];
    samples += n;
  }
};

int64_t binOf(double state, double width)
{
  return int64_t(std::floor(state / width));
}

}  // namespace

struct SqliteExperienceStore::Cache
{
  struct TaskInfo
  {
    double bin_width = 0.0;
    std::vector<std::string> joint_names;
  };
  struct Merged
  {
    bool valid = false;
    int64_t trial_limit = 0;
    std::map<int64_t, BinMax> bins;  // corrected bin -> max
  };
  struct StrategyData
  {
    std::map<int64_t, std::map<int64_t, BinMax>> raw_bins;  // trial -> raw bin -> max
    std::map<int64_t, StrategyProgress> progress;           // trial -> sums
    Merged merged;
  };

  bool loaded = false;
  int64_t data_version = -1;
  std::map<std::string, TaskInfo> tasks;
  std::map<int64_t, std::string> trial_task;
  std::map<int64_t, double> offsets;
  std::map<std::pair<std::string, std::string>, StrategyData> data;
  ExperienceCounts counts;

  double offsetOf(int64_t trial) const
  {
    auto it = offsets.find(trial);
    return it == offsets.end() ? 0.0 : it->second;
  }

  void addProgress(StrategyProgress& p, AttemptOutcome outcome, ReattemptCause cause, double duration_s,
                   double progress_abs)
  {
    if (outcome == AttemptOutcome::TASK_COMPLETE || outcome == AttemptOutcome::STRATEGY_FINISHED ||
        (outcome == AttemptOutcome::CONDITION_FIRED && cause == ReattemptCause::REGRASP))
    {
      p.productive_attempts++;
      p.productive_duration_s += duration_s;
      p.productive_progress += progress_abs;
    }
    else if (outcome == AttemptOutcome::CONDITION_FIRED && cause == ReattemptCause::STRATEGY_SWITCH)
    {
      p.switch_attempts++;
      p.switch_duration_s += duration_s;
    }
    else
    {
      p.failed_attempts++;
    }
  }

  // Corrected-state bins of one trial merged into `out`.
  void mergeTrial(std::map<int64_t, BinMax>& out, int64_t trial, const std::map<int64_t, BinMax>& raw, double width)
  {
    const double offset = offsetOf(trial);
    for (const auto& [bin, m] : raw)
    {
      const double center = (double(bin) + 0.5) * width - offset;
      out[binOf(center, width)].merge(m.max_abs, m.samples);
    }
  }
};

SqliteExperienceStore::SqliteExperienceStore(const std::string& path) : SqliteExperienceStore(path, Options()) {}

SqliteExperienceStore::SqliteExperienceStore(const std::string& path, const Options& options)
    : path_(path), options_(options), cache_(std::make_unique<Cache>())
{
  const int flags = options.read_only ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) != SQLITE_OK)
  {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw ExperienceStoreError("cannot open experience store " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, options.busy_timeout_ms);
  sqlite3_extended_result_codes(db_, 1);
  try
  {
    createOrCheckSchema();
  }
  catch (...)
  {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

SqliteExperienceStore::~SqliteExperienceStore()
{
  sqlite3_finalize(data_version_stmt_);
  if (db_)
    sqlite3_close(db_);
}

void SqliteExperienceStore::exec(const char* sql) const
{
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK)
  {
    std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw ExperienceStoreError("experience store " + path_ + ": " + msg);
  }
}

void SqliteExperienceStore::createOrCheckSchema()
{
  int version = 0;
  {
    // The first read of a file that is not a database fails here ("file is not a database").
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(db_, "PRAGMA user_version", -1, &stmt, nullptr) != SQLITE_OK ||
        sqlite3_step(stmt) != SQLITE_ROW)
    {
      const std::string msg = sqlite3_errmsg(db_);
      sqlite3_finalize(stmt);
      throw ExperienceStoreError("experience store " + path_ + " cannot be read: " + msg +
                                 " (is it an adaptive_bt experience store? it may be corrupt)");
    }
    version = sqlite3_column_int(stmt, 0);
    sqlite3_finalize(stmt);
  }
  if (version > kSchemaVersion)
    throw ExperienceStoreError("experience store " + path_ + " has schema version " + std::to_string(version) +
                               ", newer than this build reads (" + std::to_string(kSchemaVersion) +
                               "); use a newer adaptive_bt or another file");
  if (version == 0)
  {
    // Either a new file or an SQLite file of someone else's.
    int tables = 0;
    {
      Statement s(db_, "SELECT count(*) FROM sqlite_master", path_);
      if (s.step())
        tables = int(s.int64(0));
    }
    if (tables != 0)
      throw ExperienceStoreError("experience store " + path_ +
                                 " is an SQLite database but not an adaptive_bt experience store (no schema version)");
    if (options_.read_only)
      throw ExperienceStoreError("experience store " + path_ + " is empty (no schema); nothing to read");
    exec("PRAGMA journal_mode=WAL");
    exec("BEGIN IMMEDIATE");
    try
    {
      exec(kSchema);
      exec("INSERT INTO meta(key, value) VALUES('created_by', 'adaptive_bt'), ('schema_version', '1')");
      exec("PRAGMA user_version=1");
      exec("COMMIT");
    }
    catch (...)
    {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
  else if (!options_.read_only)
  {
    exec("PRAGMA journal_mode=WAL");
  }
  exec(options_.durable ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
  exec("PRAGMA foreign_keys=ON");
}

void SqliteExperienceStore::refreshIfChanged() const
{
  // Called before every query: the prepared statement is kept (preparing costs microseconds).
  if (!data_version_stmt_ &&
      sqlite3_prepare_v2(db_, "PRAGMA data_version", -1, &data_version_stmt_, nullptr) != SQLITE_OK)
    throw ExperienceStoreError("experience store " + path_ + ": " + sqlite3_errmsg(db_));
  int64_t version = 0;
  const int rc = sqlite3_step(data_version_stmt_);
  if (rc == SQLITE_ROW)
    version = sqlite3_column_int64(data_version_stmt_, 0);
  sqlite3_reset(data_version_stmt_);
  if (rc != SQLITE_ROW)
    throw ExperienceStoreError("experience store " + path_ + ": " + sqlite3_errmsg(db_));
  if (!cache_->loaded || version != cache_->data_version)
  {
    loadCache();
    cache_->data_version = version;
  }
}

void SqliteExperienceStore::loadCache() const
{
  Cache fresh;
  {
    Statement s(db_, "SELECT task, state_bin_width, joint_names FROM tasks", path_);
    while (s.step())
    {
      std::vector<std::string> names;
      const std::string joined = s.text(2);
      if (!joined.empty())
        for (StringView n : splitString(joined, ';'))
          names.emplace_back(n);
      fresh.tasks[s.text(0)] = { s.real(1), std::move(names) };
    }
  }
  {
    Statement s(db_, "SELECT id, task FROM trials", path_);
    while (s.step())
      fresh.trial_task[s.int64(0)] = s.text(1);
    fresh.counts.trials = fresh.trial_task.size();
  }
  {
    Statement s(db_, "SELECT trial_id, offset FROM state_offsets", path_);
    while (s.step())
      fresh.offsets[s.int64(0)] = s.real(1);
  }
  std::map<int64_t, std::pair<int64_t, std::pair<std::string, std::string>>> attempt_keys;
  {
    Statement s(db_,
                "SELECT id, trial_id, task, strategy, outcome, cause, duration_s, abs(end_state - start_state), "
                "sample_count FROM attempts",
                path_);
    while (s.step())
    {
      const int64_t id = s.int64(0);
      const int64_t trial = s.int64(1);
      auto key = std::make_pair(s.text(2), s.text(3));
      auto& sd = fresh.data[key];
      fresh.addProgress(sd.progress[trial], attemptOutcomeFromString(s.text(4)), reattemptCauseFromString(s.text(5)),
                        s.real(6), s.real(7));
      attempt_keys[id] = { trial, key };
      fresh.counts.attempts++;
      fresh.counts.samples += uint64_t(s.int64(8));
    }
  }
  {
    Statement s(db_, "SELECT attempt_id, bin, samples, max_abs_effort FROM effort_bins", path_);
    while (s.step())
    {
      auto it = attempt_keys.find(s.int64(0));
      if (it == attempt_keys.end())
        continue;
      auto& sd = fresh.data[it->second.second];
      sd.raw_bins[it->second.first][s.int64(1)].merge(s.doubles(3), uint64_t(s.int64(2)));
    }
  }
  fresh.loaded = true;
  *cache_ = std::move(fresh);
}

void SqliteExperienceStore::declareTask(const std::string& task, double state_bin_width,
                                        const std::vector<std::string>& joint_names)
{
  if (!(state_bin_width > 0.0) || !std::isfinite(state_bin_width))
    throw ExperienceStoreError("experience store " + path_ + ": task '" + task +
                               "': state bin width must be a positive number, got " + formatDouble(state_bin_width));
  refreshIfChanged();
  std::string names;
  for (const auto& n : joint_names)
  {
    if (n.find(';') != std::string::npos)
      throw ExperienceStoreError("experience store " + path_ + ": joint name '" + n + "' contains ';'");
    names += (names.empty() ? "" : ";") + n;
  }
  auto it = cache_->tasks.find(task);
  if (it != cache_->tasks.end())
  {
    if (it->second.bin_width != state_bin_width || it->second.joint_names != joint_names)
    {
      std::string held;
      for (const auto& n : it->second.joint_names)
        held += (held.empty() ? "" : ";") + n;
      throw ExperienceStoreError("experience store " + path_ + ": task '" + task +
                                 "' was recorded with state bin width " + formatDouble(it->second.bin_width) +
                                 " and joints [" + held + "], now declared with " + formatDouble(state_bin_width) +
                                 " and [" + names + "]; use a new store or the same configuration");
    }
    return;
  }
  Statement s(db_, "INSERT INTO tasks(task, state_bin_width, joint_names) VALUES(?, ?, ?)", path_);
  s.bind(1, task).bind(2, state_bin_width).bind(3, names).run();
  cache_->tasks[task] = { state_bin_width, joint_names };
}

std::vector<std::string> SqliteExperienceStore::jointNames(const std::string& task) const
{
  refreshIfChanged();
  auto it = cache_->tasks.find(task);
  return it == cache_->tasks.end() ? std::vector<std::string>() : it->second.joint_names;
}

int64_t SqliteExperienceStore::beginTrial(const TrialScope& scope)
{
  refreshIfChanged();
  if (!cache_->tasks.count(scope.task))
    throw ExperienceStoreError("experience store " + path_ + ": trial of task '" + scope.task +
                               "' begun before the task was declared (declareTask)");
  Statement s(db_,
              "INSERT INTO trials(run, task, ablation, device_instance, seed, trial_index) VALUES(?, ?, ?, ?, ?, ?)",
              path_);
  s.bind(1, scope.run).bind(2, scope.task).bind(3, scope.ablation).bind(4, scope.device_instance);
  s.bind(5, int64_t(scope.seed)).bind(6, int64_t(scope.trial_index)).run();
  const int64_t id = sqlite3_last_insert_rowid(db_);
  cache_->trial_task[id] = scope.task;
  cache_->counts.trials++;
  return id;
}

int64_t SqliteExperienceStore::insertAttempt(const AttemptRecord& a)
{
  refreshIfChanged();
  auto task_it = cache_->tasks.find(a.task);
  if (task_it == cache_->tasks.end())
    throw ExperienceStoreError("experience store " + path_ + ": attempt of undeclared task '" + a.task + "'");
  const auto& info = task_it->second;
  auto trial_it = cache_->trial_task.find(a.trial_id);
  if (trial_it == cache_->trial_task.end() || trial_it->second != a.task)
    throw ExperienceStoreError("experience store " + path_ + ": attempt of task '" + a.task + "' names trial " +
                               std::to_string(a.trial_id) + ", which is not a trial of that task");
  const size_t joints = info.joint_names.size();
  for (size_t i = 0; i < a.samples.size(); ++i)
    if (a.samples[i].effort_nm.size() != joints)
      throw ExperienceStoreError("experience store " + path_ + ": attempt of task '" + a.task + "', sample " +
                                 std::to_string(i) + " has " + std::to_string(a.samples[i].effort_nm.size()) +
                                 " efforts; the task's joints are " + std::to_string(joints));

  // Binned summary of this attempt (raw state; offsets apply at query time).
  std::map<int64_t, BinMax> bins;
  std::vector<double> abs_effort(joints);
  for (const auto& sm : a.samples)
  {
    if (!std::isfinite(sm.state))
      continue;
    for (size_t j = 0; j < joints; ++j)
      abs_effort[j] = std::isfinite(sm.effort_nm[j]) ? std::fabs(sm.effort_nm[j]) : 0.0;
    bins[binOf(sm.state, info.bin_width)].merge(abs_effort, 1);
  }

  exec("BEGIN IMMEDIATE");
  int64_t id = 0;
  try
  {
    {
      Statement s(db_,
                  "INSERT INTO attempts(trial_id, attempt_index, task, strategy, parameter, params, start_state, "
                  "end_state, outcome, ended_by, reason, cause, started_at_s, duration_s, sample_count) "
                  "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                  path_);
      s.bind(1, a.trial_id).bind(2, int64_t(a.attempt_index)).bind(3, a.task).bind(4, a.strategy);
      s.bind(5, a.parameter).bind(6, a.params).bind(7, a.start_state).bind(8, a.end_state);
      s.bind(9, std::string(toStr(a.outcome))).bind(10, a.ended_by).bind(11, a.reason);
      s.bind(12, std::string(toStr(a.cause))).bind(13, a.started_at_s).bind(14, a.duration_s);
      s.bind(15, int64_t(a.samples.size())).run();
      id = sqlite3_last_insert_rowid(db_);
    }
    {
      Statement s(db_, "INSERT INTO samples(attempt_id, seq, t_s, state, effort) VALUES(?, ?, ?, ?, ?)", path_);
      for (size_t i = 0; i < a.samples.size(); ++i)
      {
        const auto& sm = a.samples[i];
        s.bind(1, id).bind(2, int64_t(i)).bind(3, sm.t_s).bind(4, sm.state);
        s.bindBlob(5, sm.effort_nm.data(), sm.effort_nm.size() * sizeof(double)).run();
      }
    }
    {
      Statement s(db_, "INSERT INTO effort_bins(attempt_id, bin, samples, max_abs_effort) VALUES(?, ?, ?, ?)", path_);
      for (const auto& [bin, m] : bins)
      {
        s.bind(1, id).bind(2, bin).bind(3, int64_t(m.samples));
        s.bindBlob(4, m.max_abs.data(), m.max_abs.size() * sizeof(double)).run();
      }
    }
    exec("COMMIT");
  }
  catch (...)
  {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }

  // The cache follows only after the commit succeeded.
  auto& sd = cache_->data[{ a.task, a.strategy }];
  cache_->addProgress(sd.progress[a.trial_id], a.outcome, a.cause, a.duration_s,
                      std::fabs(a.end_state - a.start_state));
  auto& trial_bins = sd.raw_bins[a.trial_id];
  for (const auto& [bin, m] : bins)
    trial_bins[bin].merge(m.max_abs, m.samples);
  if (sd.merged.valid && a.trial_id <= sd.merged.trial_limit)
    cache_->mergeTrial(sd.merged.bins, a.trial_id, bins, info.bin_width);
  cache_->counts.attempts++;
  cache_->counts.samples += a.samples.size();
  return id;
}

void SqliteExperienceStore::insertAccounting(int64_t attempt_id, bool counted)
{
  Statement s(db_, "INSERT INTO attempt_accounting(attempt_id, counted) VALUES(?, ?)", path_);
  s.bind(1, attempt_id).bind(2, int64_t(counted ? 1 : 0)).run();
}

void SqliteExperienceStore::insertStateOffset(int64_t trial_id, double offset)
{
  if (!std::isfinite(offset))
    throw ExperienceStoreError("experience store " + path_ + ": state offset of trial " + std::to_string(trial_id) +
                               " is not a finite number");
  refreshIfChanged();
  Statement s(db_, "INSERT INTO state_offsets(trial_id, offset) VALUES(?, ?)", path_);
  s.bind(1, trial_id).bind(2, offset).run();
  cache_->offsets[trial_id] = offset;
  for (auto& [key, sd] : cache_->data)
    if (sd.raw_bins.count(trial_id))
      sd.merged.valid = false;
}

void SqliteExperienceStore::insertTrialResult(int64_t trial_id, const TrialResult& result)
{
  const bool success = result.success;
  const std::string& reason = result.reason;
  const int counted_attempts = result.counted_attempts;
  const double duration_s = result.duration_s;
  Statement s(
      db_, "INSERT INTO trial_results(trial_id, success, reason, counted_attempts, duration_s) VALUES(?, ?, ?, ?, ?)",
      path_);
  s.bind(1, trial_id).bind(2, int64_t(success ? 1 : 0)).bind(3, reason).bind(4, int64_t(counted_attempts));
  s.bind(5, duration_s).run();
}

int64_t SqliteExperienceStore::commit(const AttemptCommit& c)
{
  // Today's behaviour behind the new interface: each part is its own autocommit.
  int64_t id = 0;
  if (c.attempt)
    id = insertAttempt(*c.attempt);
  if (c.attempt_counted)
    insertAccounting(id, *c.attempt_counted);
  for (const auto& d : c.earlier_decisions)
    insertAccounting(d.attempt_id, d.counted);
  if (c.state_offset)
    insertStateOffset(c.trial_id, *c.state_offset);
  if (c.trial_result)
    insertTrialResult(c.trial_id, *c.trial_result);
  return id;
}

std::vector<EffortBin> SqliteExperienceStore::effortProfile(const ExperienceView& view, const std::string& task,
                                                            const std::string& strategy, double state_lo,
                                                            double state_hi) const
{
  refreshIfChanged();
  std::vector<EffortBin> out;
  auto task_it = cache_->tasks.find(task);
  auto data_it = cache_->data.find({ task, strategy });
  if (task_it == cache_->tasks.end() || data_it == cache_->data.end() || state_hi < state_lo)
    return out;
  const double width = task_it->second.bin_width;
  auto& sd = data_it->second;

  auto emit = [&](const std::map<int64_t, BinMax>& bins)
  {
    for (auto it = bins.lower_bound(binOf(state_lo, width)); it != bins.end() && double(it->first) * width <= state_hi;
         ++it)
      out.push_back(
          { double(it->first) * width, double(it->first + 1) * width, it->second.max_abs, it->second.samples });
  };

  if (!view.include_earlier_trials)
  {
    auto trial_it = sd.raw_bins.find(view.trial_id);
    if (trial_it == sd.raw_bins.end())
      return out;
    std::map<int64_t, BinMax> corrected;
    cache_->mergeTrial(corrected, view.trial_id, trial_it->second, width);
    emit(corrected);
    return out;
  }
  if (!sd.merged.valid || sd.merged.trial_limit != view.trial_id)
  {
    sd.merged.bins.clear();
    for (const auto& [trial, raw] : sd.raw_bins)
      if (trial <= view.trial_id)
        cache_->mergeTrial(sd.merged.bins, trial, raw, width);
    sd.merged.trial_limit = view.trial_id;
    sd.merged.valid = true;
  }
  emit(sd.merged.bins);
  return out;
}

StrategyProgress SqliteExperienceStore::progress(const ExperienceView& view, const std::string& task,
                                                 const std::string& strategy) const
{
  refreshIfChanged();
  StrategyProgress total;
  auto data_it = cache_->data.find({ task, strategy });
  if (data_it == cache_->data.end())
    return total;
  for (const auto& [trial, p] : data_it->second.progress)
  {
    if (view.include_earlier_trials ? trial > view.trial_id : trial != view.trial_id)
      continue;
    total.productive_attempts += p.productive_attempts;
    total.productive_duration_s += p.productive_duration_s;
    total.productive_progress += p.productive_progress;
    total.switch_attempts += p.switch_attempts;
    total.switch_duration_s += p.switch_duration_s;
    total.failed_attempts += p.failed_attempts;
  }
  return total;
}

ExperienceCounts SqliteExperienceStore::counts() const
{
  refreshIfChanged();
  return cache_->counts;
}

std::string SqliteExperienceStore::integrityCheck() const
{
  Statement s(db_, "PRAGMA integrity_check", path_);
  std::string result;
  while (s.step())
    result += (result.empty() ? "" : "; ") + s.text(0);
  return result;
}

}  // namespace adaptive_bt
