#include "adaptive_bt/experience/sqlite_experience_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <utility>

#include "adaptive_bt/core/basic_types.h"
#include "sqlite_schema.h"
#include "sqlite_statement.h"
#include "sqlite_statement_cache.h"

namespace adaptive_bt
{
using sqlite_store::Statement;
using sqlite_store::StoreBusy;

namespace
{
int64_t binOf(double state, double width)
{
  // Clamped so that a huge (finite) state cannot overflow the integer bin index.
  constexpr double kLimit = 4.0e18;
  return int64_t(std::clamp(std::floor(state / width), -kLimit, kLimit));
}

/// The pause before try `n + 1` of something SQLite reported busy: 2 ms doubling up to
/// 256 ms, with ±50 % jitter so that writers that collided once do not collide again in step.
std::chrono::microseconds busyPause(int n)
{
  static thread_local std::minstd_rand rng(std::random_device {}());
  const double base_us = 2000.0 * double(1 << std::min(n - 1, 7));
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  return std::chrono::microseconds(int64_t(base_us * jitter(rng)));
}

/// Rows of samples per INSERT statement (6 parameters each; SQLite allows 32766). Fewer
/// statements cost less per row (each runs in a statement journal); 1000 was slower than 200.
constexpr size_t kSamplesPerStatement = 200;

std::string samplesInsertSql(size_t rows)
{
  std::string sql = "INSERT INTO samples(attempt_id, seq, t_s, state, state_known, effort) VALUES(?, ?, ?, ?, ?, ?)";
  for (size_t r = 1; r < rows; ++r)
    sql += ", (?, ?, ?, ?, ?, ?)";
  return sql;
}

std::string joinNames(const std::vector<std::string>& names)
{
  std::string joined;
  for (const auto& n : names)
    joined += (joined.empty() ? "" : ";") + n;
  return joined;
}

std::vector<std::string> splitNames(const std::string& joined)
{
  std::vector<std::string> names;
  if (!joined.empty())
    for (StringView n : splitString(joined, ';'))
      names.emplace_back(n);
  return names;
}

}  // namespace

struct SqliteExperienceStore::BinMax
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
  std::map<int64_t, double> offsets;
  std::map<std::pair<std::string, std::string>, StrategyData> data;

  double offsetOf(int64_t trial) const
  {
    auto it = offsets.find(trial);
    return it == offsets.end() ? 0.0 : it->second;
  }

  static void addProgress(StrategyProgress& p, AttemptOutcome outcome, ReattemptCause cause, bool state_known,
                          double duration_s, double progress_abs)
  {
    // The strategy was stopped because a sensor failed: nothing is known about the strategy.
    if (outcome == AttemptOutcome::SENSOR_FAULT)
      return;
    if (!state_known)
      p.unknown_state_attempts++;
    else if (outcome == AttemptOutcome::TASK_COMPLETE || outcome == AttemptOutcome::STRATEGY_FINISHED ||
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
  if (options.busy_timeout_ms < 0 || options.busy_retries < 0)
    throw error("busy_timeout_ms and busy_retries must not be negative, got " +
                std::to_string(options.busy_timeout_ms) + " and " + std::to_string(options.busy_retries));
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
  statements_ = std::make_unique<sqlite_store::StatementCache>(db_, path_);
  try
  {
    openSchema();
  }
  catch (...)
  {
    statements_.reset();
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

SqliteExperienceStore::~SqliteExperienceStore()
{
  sqlite3_finalize(data_version_stmt_);
  statements_.reset();  // every statement is finalized before the connection closes
  if (db_)
    sqlite3_close(db_);
}

ExperienceStoreError SqliteExperienceStore::error(const std::string& what) const
{
  return ExperienceStoreError("experience store " + path_ + ": " + what);
}

void SqliteExperienceStore::exec(const char* sql) const
{
  sqlite_store::execSql(db_, path_, sql);
}

void SqliteExperienceStore::transaction(TransactionKind kind, const char* what, const std::function<void()>& body) const
{
  if (!sqlite3_get_autocommit(db_))
  {
    body();  // part of the transaction already open
    return;
  }
  auto rollback = [this]
  {
    if (!sqlite3_get_autocommit(db_))  // SQLite may have rolled back by itself already
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  };
  for (int n = 1;; ++n)
  {
    try
    {
      // IMMEDIATE takes the write lock first, waiting in the busy handler: a deferred
      // transaction that read first would fail at once (SQLITE_BUSY_SNAPSHOT) when another
      // writer committed in between, without waiting.
      exec(kind == TransactionKind::WRITE ? "BEGIN IMMEDIATE" : "BEGIN");
      body();
      exec("COMMIT");
      return;
    }
    catch (const StoreBusy& e)
    {
      rollback();
      if (n > options_.busy_retries)
        throw error(std::string(what) + ": another connection kept the store locked through " + std::to_string(n) +
                    " tries, each waiting up to " + std::to_string(options_.busy_timeout_ms) + " ms (" + e.what() +
                    "); raise Options::busy_timeout_ms or busy_retries, or find the process that holds it");
      std::this_thread::sleep_for(busyPause(n));
    }
    catch (...)
    {
      rollback();
      throw;
    }
  }
}

void SqliteExperienceStore::openSchema()
{
  int version = 0;
  int64_t objects = 0;
  transaction(TransactionKind::READ, "reading the schema version",
              [&]
              {
                // The first read of a file that is not a database fails here ("file is not a database").
                sqlite3_stmt* stmt = nullptr;
                int rc = sqlite3_prepare_v2(db_, "PRAGMA user_version", -1, &stmt, nullptr);
                if (rc == SQLITE_OK)
                  rc = sqlite3_step(stmt);
                if (rc != SQLITE_ROW)
                {
                  const std::string msg = sqlite3_errmsg(db_);
                  sqlite3_finalize(stmt);
                  sqlite_store::throwSqlite(rc, "experience store " + path_ + " cannot be read: " + msg +
                                                    " (is it an adaptive_bt experience store? it may be corrupt)");
                }
                version = sqlite3_column_int(stmt, 0);
                sqlite3_finalize(stmt);
                Statement s(db_, "SELECT count(*) FROM sqlite_master", path_);
                if (s.step())
                  objects = s.int64(0);
              });
  version_at_open_ = version;
  if (version > kSchemaVersion)
    throw ExperienceStoreError("experience store " + path_ + " has schema version " + std::to_string(version) +
                               ", newer than this build reads (" + std::to_string(kSchemaVersion) +
                               "); use a newer adaptive_bt or another file");
  if (version == 0 && objects != 0)
    throw ExperienceStoreError("experience store " + path_ +
                               " is an SQLite database but not an adaptive_bt experience store (no schema version)");
  if (options_.read_only)
  {
    if (version == 0)
      throw ExperienceStoreError("experience store " + path_ + " is empty (no schema); nothing to read");
    if (version < kSchemaVersion)
      throw ExperienceStoreError("experience store " + path_ + " has schema version " + std::to_string(version) +
                                 " (from before unknown task states); this build reads version " +
                                 std::to_string(kSchemaVersion) +
                                 " and does not change a file it opens read-only. Migrate it once with "
                                 "`experience migrate " +
                                 path_ + "` (or open it writable, which migrates it); the file is unchanged");
  }
  else
  {
    if (version < kSchemaVersion)
      createOrMigrateSchema();
    switchToWal();
  }
  exec(options_.durable ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
  exec("PRAGMA foreign_keys=ON");
}

void SqliteExperienceStore::createOrMigrateSchema()
{
  // The migration drops and rebuilds tables that foreign keys refer to; the pragma is a no-op
  // inside a transaction, so it is set before.
  exec("PRAGMA foreign_keys=OFF");
  transaction(TransactionKind::WRITE, "creating or migrating the schema",
              [&]
              {
                // Read again under the write lock: another process may have created or migrated
                // the file since it was first read (two sim_demo runs started together).
                Statement v(db_, "SELECT (SELECT user_version FROM pragma_user_version), count(*) FROM sqlite_master",
                            path_);
                v.step();
                const int version = int(v.int64(0));
                const int64_t objects = v.int64(1);
                v.reset();
                version_at_open_ = version;
                if (version == kSchemaVersion)
                  return;
                if (version == 0 && objects == 0)
                  sqlite_store::createSchema(db_, path_);
                else if (version == 0)
                  throw ExperienceStoreError("experience store " + path_ +
                                             " is an SQLite database but not an adaptive_bt experience store (another "
                                             "program created tables in it while it was being opened)");
                else if (version == 1)
                  sqlite_store::migrateFromVersion1(db_, path_);
                else
                  throw ExperienceStoreError("experience store " + path_ + " has schema version " +
                                             std::to_string(version) + ", which this build cannot open (it reads " +
                                             std::to_string(kSchemaVersion) + " and migrates 1)");
              });
}

void SqliteExperienceStore::switchToWal()
{
  if (path_.empty() || path_ == ":memory:")
    return;  // a temporary or in-memory database has no WAL
  // The journal mode is a property of the file: after the first switch the query finds "wal"
  // and takes no lock. The switch itself needs every other connection out of the file, and
  // SQLite does not call the busy handler for it (it fails at once with SQLITE_BUSY, or keeps
  // the old mode): it is retried here, for as long as the busy timeout would have waited.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.busy_timeout_ms);
  std::string mode;
  for (int n = 1;; ++n)
  {
    try
    {
      // Each statement is finished before the next: an unfinished one counts as an open
      // transaction, inside which the mode cannot change.
      for (const char* sql : { "PRAGMA journal_mode", "PRAGMA journal_mode=WAL" })
      {
        Statement s(db_, sql, path_);
        if (s.step())
          mode = s.text(0);
        s.reset();
        if (mode == "wal")
          return;
      }
    }
    catch (const StoreBusy&)
    {
    }
    if (std::chrono::steady_clock::now() >= deadline)
      throw error("cannot switch to the WAL journal: another connection kept the file locked for " +
                  std::to_string(options_.busy_timeout_ms) + " ms (journal mode still '" + mode + "' after " +
                  std::to_string(n) + " tries)");
    std::this_thread::sleep_for(busyPause(n));
  }
}

void SqliteExperienceStore::refreshIfChanged() const
{
  // Called before every query, so it stays one step of a kept statement (preparing costs
  // microseconds); a changed version reloads in a read transaction of its own.
  if (!data_version_stmt_ &&
      sqlite3_prepare_v2(db_, "PRAGMA data_version", -1, &data_version_stmt_, nullptr) != SQLITE_OK)
    throw error(sqlite3_errmsg(db_));
  const int rc = sqlite3_step(data_version_stmt_);
  const int64_t version = rc == SQLITE_ROW ? sqlite3_column_int64(data_version_stmt_, 0) : -1;
  sqlite3_reset(data_version_stmt_);
  if (rc != SQLITE_ROW && !sqlite_store::isBusy(rc))
    throw error(sqlite3_errmsg(db_));
  // Busy: reload anyway, through the transaction's retries.
  if (rc != SQLITE_ROW || !cache_->loaded || version != cache_->data_version)
  {
    loadCache();
    cache_->data_version = version;
  }
}

void SqliteExperienceStore::loadCache() const
{
  Cache fresh;
  transaction(TransactionKind::READ, "loading the summaries",
              [&]
              {
                fresh = Cache();
                {
                  Statement s(db_, "SELECT task, state_bin_width, joint_names FROM tasks", path_);
                  while (s.step())
                    fresh.tasks[s.text(0)] = { s.real(1), splitNames(s.text(2)) };
                }
                {
                  Statement s(db_, "SELECT trial_id, offset FROM state_offsets", path_);
                  while (s.step())
                    fresh.offsets[s.int64(0)] = s.real(1);
                }
                std::map<int64_t, std::pair<int64_t, std::pair<std::string, std::string>>> attempt_keys;
                {
                  Statement s(db_,
                              "SELECT id, trial_id, task, strategy, outcome, cause, duration_s, "
                              "abs(end_state - start_state), state_known FROM attempts",
                              path_);
                  while (s.step())
                  {
                    const int64_t trial = s.int64(1);
                    auto key = std::make_pair(s.text(2), s.text(3));
                    Cache::addProgress(fresh.data[key].progress[trial], attemptOutcomeFromString(s.text(4)),
                                       reattemptCauseFromString(s.text(5)), s.int64(8) != 0, s.real(6), s.real(7));
                    attempt_keys[s.int64(0)] = { trial, key };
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
              });
  fresh.loaded = true;
  *cache_ = std::move(fresh);
}

void SqliteExperienceStore::declareTask(const std::string& task, double state_bin_width,
                                        const std::vector<std::string>& joint_names)
{
  if (!(state_bin_width > 0.0) || !std::isfinite(state_bin_width))
    throw error("task '" + task + "': state bin width must be a positive number, got " + formatDouble(state_bin_width));
  for (const auto& n : joint_names)
    if (n.find(';') != std::string::npos)
      throw error("joint name '" + n + "' contains ';'");
  const std::string names = joinNames(joint_names);
  auto mustMatch = [&](double held_width, const std::vector<std::string>& held_names)
  {
    if (held_width != state_bin_width || held_names != joint_names)
      throw error("task '" + task + "' was recorded with state bin width " + formatDouble(held_width) +
                  " and joints [" + joinNames(held_names) + "], now declared with " + formatDouble(state_bin_width) +
                  " and [" + names + "]; use a new store or the same configuration");
  };
  refreshIfChanged();
  auto it = cache_->tasks.find(task);
  if (it != cache_->tasks.end())
  {
    mustMatch(it->second.bin_width, it->second.joint_names);
    return;
  }
  transaction(TransactionKind::WRITE, "declaring a task",
              [&]
              {
                // Another process may have declared it since the cache was read.
                Statement held(db_, "SELECT state_bin_width, joint_names FROM tasks WHERE task = ?", path_);
                held.bind(1, task);
                if (held.step())
                {
                  mustMatch(held.real(0), splitNames(held.text(1)));
                  return;
                }
                Statement s(db_, "INSERT INTO tasks(task, state_bin_width, joint_names) VALUES(?, ?, ?)", path_);
                s.bind(1, task).bind(2, state_bin_width).bind(3, names).run();
              });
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
    throw error("trial of task '" + scope.task + "' begun before the task was declared (declareTask)");
  int64_t id = 0;
  transaction(TransactionKind::WRITE, "beginning a trial",
              [&]
              {
                Statement s(db_,
                            "INSERT INTO trials(run, task, ablation, device_instance, seed, trial_index) "
                            "VALUES(?, ?, ?, ?, ?, ?)",
                            path_);
                s.bind(1, scope.run).bind(2, scope.task).bind(3, scope.ablation).bind(4, scope.device_instance);
                s.bind(5, int64_t(scope.seed)).bind(6, int64_t(scope.trial_index)).run();
                id = sqlite3_last_insert_rowid(db_);
              });
  return id;
}

void SqliteExperienceStore::validate(const AttemptCommit& c) const
{
  const std::string commit_for = "commit for trial " + std::to_string(c.trial_id) + ": ";
  if (c.trial_id == 0 && (c.attempt || c.state_offset || c.trial_result))
    throw error(commit_for + "an attempt, a state offset or a trial result needs the trial it belongs to (trial_id)");
  if (c.attempt_counted && !c.attempt)
    throw error(commit_for + "attempt_counted without an attempt");
  std::set<int64_t> decided;
  for (const auto& d : c.earlier_decisions)
    if (!decided.insert(d.attempt_id).second)
      throw error(commit_for + "decides attempt " + std::to_string(d.attempt_id) + " twice");
  if (c.state_offset && !std::isfinite(*c.state_offset))
    throw error("state offset of trial " + std::to_string(c.trial_id) + " is not finite (" +
                formatDouble(*c.state_offset) + ")");
  if (c.trial_result)
  {
    if (!std::isfinite(c.trial_result->duration_s))
      throw error("duration_s of the result of trial " + std::to_string(c.trial_id) + " is not finite (" +
                  formatDouble(c.trial_result->duration_s) + ")");
    if (c.trial_result->counted_attempts < 0)
      throw error("counted_attempts of the result of trial " + std::to_string(c.trial_id) + " is negative (" +
                  std::to_string(c.trial_result->counted_attempts) + ")");
  }
  if (!c.attempt)
    return;

  const AttemptRecord& a = *c.attempt;
  const std::string of = "attempt " + std::to_string(a.attempt_index) + " of task '" + a.task + "'";
  if (a.trial_id != c.trial_id)
    throw error(of + " names trial " + std::to_string(a.trial_id) + ", but the commit is for trial " +
                std::to_string(c.trial_id));
  auto task_it = cache_->tasks.find(a.task);
  if (task_it == cache_->tasks.end())
    throw error("attempt of undeclared task '" + a.task + "'");
  const Cache::TaskInfo& info = task_it->second;
  auto mustBeFinite = [&](const char* name, double v)
  {
    if (!std::isfinite(v))
      throw error(of + ": " + name + " is not finite (" + formatDouble(v) + ")" +
                  (a.state_known ? "" : "; it is recorded even when the state is unknown"));
  };
  mustBeFinite("parameter", a.parameter);
  mustBeFinite("started_at_s", a.started_at_s);
  mustBeFinite("duration_s", a.duration_s);
  const char* const unknown_hint =
      "; with state_known every state must be finite (an estimator that threw or gave "
      "a non-finite value leaves the attempt's state unknown: state_known = false)";
  if (a.state_known)
    for (auto [name, v] : { std::make_pair("start_state", a.start_state), std::make_pair("end_state", a.end_state) })
      if (!std::isfinite(v))
        throw error(of + ": " + name + " is not finite (" + formatDouble(v) + ")" + unknown_hint);
  const size_t joints = info.joint_names.size();
  for (size_t i = 0; i < a.samples.size(); ++i)
  {
    const EffortSample& sm = a.samples[i];
    const std::string sample = of + ", sample " + std::to_string(i);
    if (sm.effort_nm.size() != joints)
      throw error(sample + " has " + std::to_string(sm.effort_nm.size()) + " efforts; the task's joints are " +
                  std::to_string(joints));
    if (!std::isfinite(sm.t_s))
      throw error(sample + " has a non-finite t_s (" + formatDouble(sm.t_s) + ")");
    if (a.state_known && !std::isfinite(sm.state))
      throw error(sample + " has a non-finite task state (" + formatDouble(sm.state) + ")" + unknown_hint);
  }
}

void SqliteExperienceStore::validateAgainstRows(const AttemptCommit& c) const
{
  // Inside the write transaction: what these read cannot change before the commit.
  if (c.trial_id != 0)
  {
    Statement t(*statements_,
                "SELECT task, EXISTS(SELECT 1 FROM trial_results WHERE trial_id = t.id), "
                "EXISTS(SELECT 1 FROM state_offsets WHERE trial_id = t.id) FROM trials t WHERE id = ?");
    t.bind(1, c.trial_id);
    const std::string trial = "trial " + std::to_string(c.trial_id);
    if (!t.step())
      throw error(c.attempt ? "attempt of task '" + c.attempt->task + "' names " + trial +
                                  ", which is not a trial of that task (it does not exist)"
                            : "commit for " + trial + ", which does not exist");
    if (c.attempt && t.text(0) != c.attempt->task)
      throw error("attempt of task '" + c.attempt->task + "' names " + trial +
                  ", which is not a trial of that task (it is of '" + t.text(0) + "')");
    if (t.int64(1) && (c.attempt || c.trial_result))
      throw error(trial + " has already ended; it takes no further attempt and no second result");
    if (t.int64(2) && c.state_offset)
      throw error(trial + " already has a state offset");
  }
  Statement q(*statements_,
              "SELECT trial_id, (SELECT counted FROM attempt_accounting WHERE attempt_id = a.id) FROM attempts a "
              "WHERE id = ?");
  for (const auto& d : c.earlier_decisions)
  {
    const std::string attempt = "attempt " + std::to_string(d.attempt_id);
    q.bind(1, d.attempt_id);
    if (!q.step())
      throw error("accounting decision: " + attempt + " does not exist");
    if (c.trial_id != 0 && q.int64(0) != c.trial_id)
      throw error("accounting decision: " + attempt + " is of trial " + std::to_string(q.int64(0)) + ", not of trial " +
                  std::to_string(c.trial_id));
    if (!q.isNull(1))
      throw error("accounting decision: " + attempt + " is already decided (counted = " + std::to_string(q.int64(1)) +
                  ")");
    q.reset();
  }
}

int64_t SqliteExperienceStore::insertAttempt(const AttemptRecord& a, const std::map<int64_t, BinMax>& bins)
{
  const std::optional<double> no_state;
  Statement s(*statements_,
              "INSERT INTO attempts(trial_id, attempt_index, task, strategy, parameter, params, start_state, "
              "end_state, state_known, outcome, ended_by, reason, cause, started_at_s, duration_s, sample_count) "
              "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  s.bind(1, a.trial_id).bind(2, int64_t(a.attempt_index)).bind(3, a.task).bind(4, a.strategy);
  s.bind(5, a.parameter).bind(6, a.params);
  s.bind(7, a.state_known ? std::optional<double>(a.start_state) : no_state);
  s.bind(8, a.state_known ? std::optional<double>(a.end_state) : no_state);
  s.bind(9, int64_t(a.state_known ? 1 : 0)).bind(10, std::string(toStr(a.outcome))).bind(11, a.ended_by);
  s.bind(12, a.reason).bind(13, std::string(toStr(a.cause))).bind(14, a.started_at_s).bind(15, a.duration_s);
  s.bind(16, int64_t(a.samples.size())).run();
  const int64_t id = sqlite3_last_insert_rowid(db_);

  // Samples go in many rows per statement, the last few one row per statement (so only two
  // sample statements are ever prepared).
  auto insertSamples = [&](size_t first, size_t rows, Statement& st)
  {
    for (size_t r = 0; r < rows; ++r)
    {
      const auto& sm = a.samples[first + r];
      const int p = int(r) * 6;
      st.bind(p + 1, id).bind(p + 2, int64_t(first + r)).bind(p + 3, sm.t_s);
      st.bind(p + 4, a.state_known ? std::optional<double>(sm.state) : no_state);
      st.bind(p + 5, int64_t(a.state_known ? 1 : 0));
      st.bindBlob(p + 6, sm.effort_nm.data(), sm.effort_nm.size() * sizeof(double));
    }
    st.run();
  };
  const size_t full_chunks = a.samples.size() / kSamplesPerStatement;
  if (full_chunks > 0)
  {
    Statement chunk(*statements_, samplesInsertSql(kSamplesPerStatement));
    for (size_t c = 0; c < full_chunks; ++c)
      insertSamples(c * kSamplesPerStatement, kSamplesPerStatement, chunk);
  }
  Statement one(*statements_, samplesInsertSql(1));
  for (size_t i = full_chunks * kSamplesPerStatement; i < a.samples.size(); ++i)
    insertSamples(i, 1, one);
  Statement bin(*statements_, "INSERT INTO effort_bins(attempt_id, bin, samples, max_abs_effort) VALUES(?, ?, ?, ?)");
  for (const auto& [b, m] : bins)
  {
    bin.bind(1, id).bind(2, b).bind(3, int64_t(m.samples));
    bin.bindBlob(4, m.max_abs.data(), m.max_abs.size() * sizeof(double)).run();
  }
  return id;
}

int64_t SqliteExperienceStore::commit(const AttemptCommit& c)
{
  refreshIfChanged();
  validate(c);

  // Binned summary of the attempt (raw state; offsets apply at query time). An attempt of
  // unknown state has none: its efforts cannot be placed on the state axis.
  std::map<int64_t, BinMax> bins;
  const Cache::TaskInfo* info = c.attempt ? &cache_->tasks.at(c.attempt->task) : nullptr;
  if (c.attempt && c.attempt->state_known)
  {
    std::vector<double> abs_effort(info->joint_names.size());
    for (const auto& sm : c.attempt->samples)
    {
      for (size_t j = 0; j < abs_effort.size(); ++j)
        abs_effort[j] = std::isfinite(sm.effort_nm[j]) ? std::fabs(sm.effort_nm[j]) : 0.0;
      bins[binOf(sm.state, info->bin_width)].merge(abs_effort, 1);
    }
  }

  int64_t id = 0;
  transaction(TransactionKind::WRITE, "committing an attempt",
              [&]
              {
                validateAgainstRows(c);
                if (c.attempt)
                  id = insertAttempt(*c.attempt, bins);
                Statement accounting(*statements_, "INSERT INTO attempt_accounting(attempt_id, counted) VALUES(?, ?)");
                if (c.attempt_counted)
                  accounting.bind(1, id).bind(2, int64_t(*c.attempt_counted ? 1 : 0)).run();
                for (const auto& d : c.earlier_decisions)
                  accounting.bind(1, d.attempt_id).bind(2, int64_t(d.counted ? 1 : 0)).run();
                if (c.state_offset)
                {
                  Statement s(*statements_, "INSERT INTO state_offsets(trial_id, offset) VALUES(?, ?)");
                  s.bind(1, c.trial_id).bind(2, *c.state_offset).run();
                }
                if (c.trial_result)
                {
                  const TrialResult& r = *c.trial_result;
                  Statement s(*statements_,
                              "INSERT INTO trial_results(trial_id, success, reason, counted_attempts, duration_s) "
                              "VALUES(?, ?, ?, ?, ?)");
                  s.bind(1, c.trial_id).bind(2, int64_t(r.success ? 1 : 0)).bind(3, r.reason);
                  s.bind(4, int64_t(r.counted_attempts)).bind(5, r.duration_s).run();
                }
              });

  // The cache follows only after the commit succeeded.
  if (c.attempt)
  {
    const AttemptRecord& a = *c.attempt;
    auto& sd = cache_->data[{ a.task, a.strategy }];
    Cache::addProgress(sd.progress[a.trial_id], a.outcome, a.cause, a.state_known, a.duration_s,
                       a.state_known ? std::fabs(a.end_state - a.start_state) : 0.0);
    if (!bins.empty())
    {
      auto& trial_bins = sd.raw_bins[a.trial_id];
      for (const auto& [bin, m] : bins)
        trial_bins[bin].merge(m.max_abs, m.samples);
      if (sd.merged.valid && a.trial_id <= sd.merged.trial_limit)
        cache_->mergeTrial(sd.merged.bins, a.trial_id, bins, info->bin_width);
    }
  }
  if (c.state_offset)
  {
    cache_->offsets[c.trial_id] = *c.state_offset;
    for (auto& [key, sd] : cache_->data)
      if (sd.raw_bins.count(c.trial_id))
        sd.merged.valid = false;
  }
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
  if (task_it == cache_->tasks.end() || data_it == cache_->data.end() || !(state_lo <= state_hi))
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
    total.unknown_state_attempts += p.unknown_state_attempts;
  }
  return total;
}

ExperienceCounts SqliteExperienceStore::counts() const
{
  // From the rows, every time: a figure kept beside them could not show a row that is missing.
  ExperienceCounts c;
  transaction(TransactionKind::READ, "counting rows",
              [&]
              {
                Statement s(db_,
                            "SELECT (SELECT count(*) FROM trials), (SELECT count(*) FROM attempts), "
                            "(SELECT count(*) FROM samples)",
                            path_);
                s.step();
                c = { uint64_t(s.int64(0)), uint64_t(s.int64(1)), uint64_t(s.int64(2)) };
              });
  return c;
}

std::string SqliteExperienceStore::integrityCheck() const
{
  std::string result;
  transaction(TransactionKind::READ, "checking integrity",
              [&]
              {
                result.clear();
                Statement s(db_, "PRAGMA integrity_check", path_);
                while (s.step())
                  result += (result.empty() ? "" : "; ") + s.text(0);
              });
  return result;
}

}  // namespace adaptive_bt
