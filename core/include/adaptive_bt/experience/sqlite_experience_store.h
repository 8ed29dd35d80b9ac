#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "adaptive_bt/experience/experience_store.h"

struct sqlite3;
struct sqlite3_stmt;

namespace adaptive_bt
{
namespace sqlite_store
{
class StatementCache;
}

/// ExperienceStore in an embedded SQLite database.
///
/// - Schema version in `PRAGMA user_version` (kSchemaVersion); a newer or foreign file is
///   refused with ExperienceStoreError, never read. A version-1 file (before unknown task
///   states) is migrated to version 2 in one transaction when it is opened writable; a
///   read-only open refuses it and names `experience migrate PATH`.
/// - WAL journal, one transaction per commit() (attempt row, samples, effort bins, accounting,
///   offset, trial result): a crash at any instant loses at most the commit in flight.
///   `synchronous=NORMAL` is safe against a process crash; pass `durable=true` for `FULL`
///   (safe against power loss, slower).
/// - Several processes may write one store at the same time: every write is a `BEGIN
///   IMMEDIATE` transaction, which waits up to `busy_timeout_ms` for another writer, and is
///   retried with a growing pause where SQLite gives up without waiting (switching to WAL,
///   a snapshot that went stale), up to `busy_retries` times.
/// - Raw samples are kept; the selector's queries run on binned summaries (per attempt and
///   task-state bin: the largest |effort| per joint), held in memory per (task, strategy) and
///   refreshed when another process has written (`PRAGMA data_version`). Query cost grows with
///   the number of bins in range, not with the number of samples.
///
/// `path` may be ":memory:" for tests.
class SqliteExperienceStore : public ExperienceStore
{
public:
  static constexpr int kSchemaVersion = 2;

  struct Options
  {
    bool read_only = false;
    bool durable = false;
    /// How long one try waits for a lock another connection holds.
    int busy_timeout_ms = 5000;
    /// How many more times a transaction is tried when the store stays locked.
    int busy_retries = 8;
  };

  explicit SqliteExperienceStore(const std::string& path);
  SqliteExperienceStore(const std::string& path, const Options& options);
  ~SqliteExperienceStore() override;
  SqliteExperienceStore(const SqliteExperienceStore&) = delete;
  SqliteExperienceStore& operator=(const SqliteExperienceStore&) = delete;

  void declareTask(const std::string& task, double state_bin_width,
                   const std::vector<std::string>& joint_names) override;
  std::vector<std::string> jointNames(const std::string& task) const override;
  int64_t beginTrial(const TrialScope& scope) override;
  int64_t commit(const AttemptCommit& commit) override;
  std::vector<EffortBin> effortProfile(const ExperienceView& view, const std::string& task, const std::string& strategy,
                                       double state_lo, double state_hi) const override;
  StrategyProgress progress(const ExperienceView& view, const std::string& task,
                            const std::string& strategy) const override;
  ExperienceCounts counts() const override;

  /// `PRAGMA integrity_check`: "ok" or the problems found.
  std::string integrityCheck() const;
  const std::string& path() const { return path_; }
  /// The schema version the file had when it was opened: 0 for a new file, 1 for a file this
  /// open migrated, kSchemaVersion otherwise.
  int schemaVersionAtOpen() const { return version_at_open_; }
  /// The raw connection, for tools that run their own read-only queries (export, stats).
  sqlite3* handle() const { return db_; }

private:
  struct Cache;
  struct BinMax;
  enum class TransactionKind
  {
    READ,
    WRITE
  };
  void exec(const char* sql) const;
  void openSchema();
  void createOrMigrateSchema();
  void switchToWal();
  /// Runs `body` in one transaction, retried from the start while another connection holds a
  /// lock; inside an open transaction it just runs `body`.
  void transaction(TransactionKind kind, const char* what, const std::function<void()>& body) const;
  void refreshIfChanged() const;
  void loadCache() const;
  void validate(const AttemptCommit& commit) const;
  void validateAgainstRows(const AttemptCommit& commit) const;
  int64_t insertAttempt(const AttemptRecord& attempt, const std::map<int64_t, BinMax>& bins);
  /// An error that names this store and what is wrong.
  ExperienceStoreError error(const std::string& what) const;

  std::string path_;
  Options options_;
  sqlite3* db_ = nullptr;
  int version_at_open_ = 0;
  mutable sqlite3_stmt* data_version_stmt_ = nullptr;
  std::unique_ptr<sqlite_store::StatementCache> statements_;  ///< the commit path's, prepared once
  std::unique_ptr<Cache> cache_;
};

}  // namespace adaptive_bt
