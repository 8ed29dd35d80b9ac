#pragma once

#include <map>
#include <memory>
#include <string>

#include "adaptive_bt/experience/experience_store.h"

struct sqlite3;
struct sqlite3_stmt;

namespace adaptive_bt
{
/// ExperienceStore in an embedded SQLite database.
///
/// - Schema version in `PRAGMA user_version` (kSchemaVersion); a newer or foreign file is
///   refused with ExperienceStoreError, never read.
/// - WAL journal, one transaction per attempt (attempt row, samples, effort bins): a crash at
///   any instant loses at most the attempt in flight. `synchronous=NORMAL` is safe against a
///   process crash; pass `durable=true` for `FULL` (safe against power loss, slower).
/// - Raw samples are kept; the selector's queries run on binned summaries (per attempt and
///   task-state bin: the largest |effort| per joint), held in memory per (task, strategy) and
///   refreshed when another process has written (`PRAGMA data_version`). Query cost grows with
///   the number of bins in range, not with the number of samples.
///
/// `path` may be ":memory:" for tests.
class SqliteExperienceStore : public ExperienceStore
{
public:
  static constexpr int kSchemaVersion = 1;

  struct Options
  {
    bool read_only = false;
    bool durable = false;
    int busy_timeout_ms = 5000;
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
  /// The raw connection, for tools that run their own read-only queries (export, stats).
  sqlite3* handle() const { return db_; }

private:
  struct Cache;
  void exec(const char* sql) const;
  void createOrCheckSchema();
  void refreshIfChanged() const;
  void loadCache() const;
  int64_t insertAttempt(const AttemptRecord& attempt);
  void insertAccounting(int64_t attempt_id, bool counted);
  void insertStateOffset(int64_t trial_id, double offset);
  void insertTrialResult(int64_t trial_id, const TrialResult& result);

  std::string path_;
  Options options_;
  sqlite3* db_ = nullptr;
  mutable sqlite3_stmt* data_version_stmt_ = nullptr;
  std::unique_ptr<Cache> cache_;
};

}  // namespace adaptive_bt
