// The SQLite experience store: records, queries, scoping, schema errors, concurrent access
// and crash safety (a writer killed with SIGKILL at random instants).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <ostream>
#include <random>
#include <set>
#include <thread>

#include "../common/temp_dir.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace
{
/// A folder per test (its store files, its writer processes' files).
struct TempDir : abt_test::TempDir
{
  TempDir() : abt_test::TempDir("abt_store") {}
};

AttemptRecord attempt(int64_t trial, const std::string& strategy, double s0, double s1, int samples,
                      double peak_wrist_nm, AttemptOutcome outcome = AttemptOutcome::STRATEGY_FINISHED,
                      ReattemptCause cause = ReattemptCause::NOT_COUNTED, double duration_s = 4.0)
{
  AttemptRecord a;
  a.trial_id = trial;
  a.task = "tighten";
  a.strategy = strategy;
  a.start_state = s0;
  a.end_state = s1;
  a.outcome = outcome;
  a.cause = cause;
  a.duration_s = duration_s;
  a.joint_names = { "wrist", "elbow" };
  for (int i = 0; i < samples; ++i)
  {
    const double f = samples > 1 ? double(i) / double(samples - 1) : 0.0;
    EffortSample sm;
    sm.t_s = f * duration_s;
    sm.state = s0 + f * (s1 - s0);
    // The peak at the end of the attempt (the effort spike near tight).
    sm.effort_nm = { 1.0 + (peak_wrist_nm - 1.0) * f * f * f * f, -3.0 };
    a.samples.push_back(sm);
  }
  return a;
}

int64_t newTrial(ExperienceStore& store, int index = 0)
{
  store.declareTask("tighten", 0.05, { "wrist", "elbow" });
  return store.beginTrial({ "run", "tighten", "B", "needle_1", 7, index });
}

/// The message of the ExperienceStoreError that opening `path` throws ("" if it opens).
std::string openError(const std::string& path)
{
  try
  {
    SqliteExperienceStore s(path);
  }
  catch (const ExperienceStoreError& e)
  {
    return e.what();
  }
  return "";
}

double maxWrist(const std::vector<EffortBin>& bins)
{
  double m = 0.0;
  for (const auto& b : bins)
    m = std::max(m, b.max_abs_effort_nm[0]);
  return m;
}

/// How many samples the test writers give attempt `attempt_index` (varied, so a sample row
/// lost or misattributed shows up as a wrong count for that attempt).
int samplesOfAttempt(int attempt_index)
{
  return 40 + 7 * (attempt_index % 11);
}

/// Rows actually stored for one attempt.
struct StoredAttempt
{
  int64_t attempt_index = 0;
  int64_t declared_samples = 0;
  int64_t sample_rows = 0;
  int64_t accounting_rows = 0;
};

std::map<int64_t, StoredAttempt> storedAttemptsOfTrial(sqlite3* db, int64_t trial_id)
{
  std::map<int64_t, StoredAttempt> out;
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db,
                               "SELECT a.id, a.attempt_index, a.sample_count, "
                               "(SELECT count(*) FROM samples s WHERE s.attempt_id = a.id), "
                               "(SELECT count(*) FROM attempt_accounting c WHERE c.attempt_id = a.id) "
                               "FROM attempts a WHERE a.trial_id = ? ORDER BY a.id",
                               -1, &st, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_bind_int64(st, 1, trial_id);
  while (sqlite3_step(st) == SQLITE_ROW)
    out[sqlite3_column_int64(st, 0)] = { sqlite3_column_int64(st, 1), sqlite3_column_int64(st, 2),
                                         sqlite3_column_int64(st, 3), sqlite3_column_int64(st, 4) };
  sqlite3_finalize(st);
  return out;
}

int64_t queryInt(sqlite3* db, const std::string& sql)
{
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql << ": " << sqlite3_errmsg(db);
  int64_t v = -1;
  if (sqlite3_step(st) == SQLITE_ROW)
    v = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  return v;
}

}  // namespace

TEST(ExperienceStore, RecordsAttemptsAndAnswersEffortQueries)
{
  SqliteExperienceStore store(":memory:");
  const int64_t trial = newTrial(store);
  store.recordAttempt(attempt(trial, "low_torque", 2.0, 1.0, 101, 13.0));
  const ExperienceCounts c = store.counts();
  EXPECT_EQ(c.trials, 1u);
  EXPECT_EQ(c.attempts, 1u);
  EXPECT_EQ(c.samples, 101u);

  const ExperienceView view { trial, false };
  // The spike sits at the end of the attempt, near s = 1.0.
  EXPECT_NEAR(maxWrist(store.effortProfile(view, "tighten", "low_torque", 0.9, 1.1)), 13.0, 1e-9);
  EXPECT_LT(maxWrist(store.effortProfile(view, "tighten", "low_torque", 1.8, 2.0)), 2.0);
  // Efforts are stored as |effort|.
  EXPECT_NEAR(store.effortProfile(view, "tighten", "low_torque", 1.8, 2.0).front().max_abs_effort_nm[1], 3.0, 1e-9);
  EXPECT_TRUE(store.effortProfile(view, "tighten", "high_torque", 0.0, 3.0).empty());
  EXPECT_TRUE(store.effortProfile(view, "tighten", "low_torque", 5.0, 6.0).empty());
  uint64_t n = 0;
  for (const auto& b : store.effortProfile(view, "tighten", "low_torque", -10, 10))
    n += b.samples;
  EXPECT_EQ(n, 101u);

  const StrategyProgress p = store.progress(view, "tighten", "low_torque");
  EXPECT_EQ(p.productive_attempts, 1);
  EXPECT_NEAR(p.productive_progress, 1.0, 1e-12);
  EXPECT_NEAR(p.productive_duration_s, 4.0, 1e-12);
  EXPECT_EQ(store.integrityCheck(), "ok");
}

TEST(ExperienceStore, ViewsSeparateTrialsAndAblations)
{
  SqliteExperienceStore store(":memory:");
  const int64_t t1 = newTrial(store, 0);
  store.recordAttempt(attempt(t1, "low_torque", 1.0, 0.5, 20, 30.0));
  const int64_t t2 = newTrial(store, 1);
  store.recordAttempt(attempt(t2, "low_torque", 1.0, 0.5, 20, 5.0));
  // Ablations A/B: only the current trial.
  EXPECT_NEAR(maxWrist(store.effortProfile({ t2, false }, "tighten", "low_torque", 0, 2)), 5.0, 1e-9);
  // Ablation C: everything up to the current trial.
  EXPECT_NEAR(maxWrist(store.effortProfile({ t2, true }, "tighten", "low_torque", 0, 2)), 30.0, 1e-9);
  // ... but never a later one.
  EXPECT_NEAR(maxWrist(store.effortProfile({ t1, true }, "tighten", "low_torque", 0, 2)), 30.0, 1e-9);
  EXPECT_EQ(store.progress({ t1, true }, "tighten", "low_torque").productive_attempts, 1);
  EXPECT_EQ(store.progress({ t2, true }, "tighten", "low_torque").productive_attempts, 2);
  EXPECT_EQ(store.progress({ t2, false }, "tighten", "low_torque").productive_attempts, 1);
}

TEST(ExperienceStore, StateOffsetsShiftATrialWithoutRewritingIt)
{
  TempDir dir;
  const std::string path = dir.file("x.db");
  int64_t trial = 0;
  {
    SqliteExperienceStore store(path);
    trial = newTrial(store);
    // Raw states 12.6 -> 8.6 (a default guess); the valve turned out tight at 8.6.
    store.recordAttempt(attempt(trial, "high_torque", 12.6, 8.6, 401, 20.0));
    EXPECT_NEAR(maxWrist(store.effortProfile({ trial, true }, "tighten", "high_torque", 8.5, 8.7)), 20.0, 1e-9);
    store.recordStateOffset(trial, 8.6);
    // Now the spike reads at s = 0.
    EXPECT_NEAR(maxWrist(store.effortProfile({ trial, true }, "tighten", "high_torque", -0.1, 0.1)), 20.0, 1e-9);
    EXPECT_TRUE(store.effortProfile({ trial, true }, "tighten", "high_torque", 8.5, 8.7).empty());
  }
  // The raw rows are untouched; a new connection sees the same corrected view.
  SqliteExperienceStore reopened(path);
  EXPECT_NEAR(maxWrist(reopened.effortProfile({ trial, false }, "tighten", "high_torque", -0.1, 0.1)), 20.0, 1e-9);
  sqlite3* db = reopened.handle();
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "SELECT max(state) FROM samples", -1, &st, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_NEAR(sqlite3_column_double(st, 0), 12.6, 1e-9);
  sqlite3_finalize(st);
}

TEST(ExperienceStore, RejectsInconsistentInput)
{
  SqliteExperienceStore store(":memory:");
  const int64_t trial = newTrial(store);
  EXPECT_THROW(store.declareTask("tighten", 0.1, { "wrist", "elbow" }), ExperienceStoreError);
  EXPECT_THROW(store.declareTask("tighten", 0.05, { "wrist" }), ExperienceStoreError);
  EXPECT_THROW(store.declareTask("other", 0.0, {}), ExperienceStoreError);
  AttemptRecord bad = attempt(trial, "low_torque", 1, 0, 3, 2);
  bad.samples[1].effort_nm.pop_back();
  try
  {
    store.recordAttempt(bad);
    FAIL();
  }
  catch (const ExperienceStoreError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("sample 1 has 1 efforts"));
  }
  AttemptRecord wrong_trial = attempt(trial + 5, "low_torque", 1, 0, 3, 2);
  EXPECT_THROW(store.recordAttempt(wrong_trial), ExperienceStoreError);
  EXPECT_EQ(store.counts().attempts, 0u);  // nothing half-written
  EXPECT_THROW(store.beginTrial({ "run", "undeclared", "", "", 0, 0 }), ExperienceStoreError);
  // NaN readings are kept raw but never win a maximum.
  AttemptRecord nan = attempt(trial, "low_torque", 1, 0, 3, 2);
  nan.samples[0].effort_nm[0] = std::nan("");
  store.recordAttempt(nan);
  EXPECT_TRUE(std::isfinite(maxWrist(store.effortProfile({ trial, false }, "tighten", "low_torque", -1, 2))));
}

TEST(ExperienceStore, CorruptForeignAndNewerFilesGiveClearErrors)
{
  TempDir dir;
  {
    std::ofstream(dir.file("garbage.db")) << std::string(8192, 'x');
  }
  EXPECT_THAT(openError(dir.file("garbage.db")), HasSubstr("garbage.db"));
  EXPECT_THAT(openError(dir.file("garbage.db")), HasSubstr("not a database"));

  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(dir.file("foreign.db").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THAT(openError(dir.file("foreign.db")), HasSubstr("not an adaptive_bt experience store"));

  EXPECT_EQ(openError(dir.file("newer.db")), "");  // creates it
  ASSERT_EQ(sqlite3_open(dir.file("newer.db").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA user_version=99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THAT(openError(dir.file("newer.db")), HasSubstr("schema version 99, newer than this build reads (2)"));

  // A truncated database (a half-copied file).
  {
    SqliteExperienceStore s(dir.file("full.db"));
    const int64_t t = newTrial(s);
    for (int i = 0; i < 20; ++i)
      s.recordAttempt(attempt(t, "low_torque", 1, 0, 200, 5));
  }
  fs::resize_file(dir.file("full.db"), 3000);
  EXPECT_THROW(
      {
        SqliteExperienceStore s(dir.file("full.db"));
        s.counts();
        if (s.integrityCheck() != "ok")
          throw ExperienceStoreError("integrity: " + s.integrityCheck());
      },
      ExperienceStoreError);
}

TEST(ExperienceStore, AReaderQueriesWhileAWriterWrites)
{
  TempDir dir;
  const std::string path = dir.file("shared.db");
  {
    SqliteExperienceStore init(path);
    newTrial(init);
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    try
    {
      SqliteExperienceStore writer(path);
      writer.declareTask("tighten", 0.05, { "wrist", "elbow" });
      for (int i = 0; i < 200; ++i)
        writer.recordAttempt(attempt(1, "low_torque", 2.0, 1.0, 200, 10.0 + i));
      _exit(0);
    }
    catch (...)
    {
      _exit(3);
    }
  }
  SqliteExperienceStore reader(path, { /*read_only=*/true });
  uint64_t last = 0;
  int queries = 0;
  while (true)
  {
    int status = 0;
    const bool done = waitpid(child, &status, WNOHANG) == child;
    const uint64_t n = reader.counts().attempts;
    EXPECT_GE(n, last);  // never goes back
    last = n;
    reader.effortProfile({ 1, true }, "tighten", "low_torque", 0.0, 3.0);
    ++queries;
    if (done)
    {
      ASSERT_TRUE(WIFEXITED(status));
      ASSERT_EQ(WEXITSTATUS(status), 0);
      break;
    }
  }
  EXPECT_EQ(reader.counts().attempts, 200u);
  EXPECT_NEAR(maxWrist(reader.effortProfile({ 1, true }, "tighten", "low_torque", 0.0, 3.0)), 209.0, 1e-9);
  EXPECT_GT(queries, 1);
}

// A writer killed with SIGKILL at random instants, many times: after each kill the store opens,
// passes integrity_check, and holds every attempt the writer reported committed (at most the
// one in flight is lost), each with all of its sample rows and its accounting (one commit).
TEST(ExperienceStore, SurvivesSigkillAtRandomInstants)
{
  TempDir dir;
  const std::string path = dir.file("crash.db");
  int64_t trial = 0;
  {
    SqliteExperienceStore init(path);
    trial = newTrial(init);
  }
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> delay_us(0, 30000);
  constexpr int kKills = 40;
  uint64_t committed_before = 0;
  for (int k = 0; k < kKills; ++k)
  {
    int pipe_fd[2];
    ASSERT_EQ(pipe(pipe_fd), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      close(pipe_fd[0]);
      SqliteExperienceStore writer(path);
      writer.declareTask("tighten", 0.05, { "wrist", "elbow" });
      if (write(pipe_fd[1], "R", 1) != 1)  // ready: opened, about to commit
        _exit(4);
      for (int i = 0;; ++i)
      {
        AttemptRecord a = attempt(trial, "low_torque", 2.0, 1.0, samplesOfAttempt(i), 12.0);
        a.attempt_index = i;
        AttemptCommit c;
        c.trial_id = trial;
        c.attempt = &a;
        c.attempt_counted = i % 2 == 0;
        writer.commit(c);
        if (write(pipe_fd[1], "C", 1) != 1)  // one more attempt committed
          _exit(4);
      }
    }
    close(pipe_fd[1]);
    // Half of the kills are timed from the fork (they also hit the open), half from the moment
    // the writer is ready (they hit commits even when a slow disk makes opening slow).
    char buf[256];
    uint64_t reported = 0;
    if (k % 2 == 1 && read(pipe_fd[0], buf, 1) == 1)
      reported += buf[0] == 'C';
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ssize_t got;
    while ((got = read(pipe_fd[0], buf, sizeof(buf))) > 0)
      reported += uint64_t(std::count(buf, buf + got, 'C'));
    close(pipe_fd[0]);

    SqliteExperienceStore after(path);
    ASSERT_EQ(after.integrityCheck(), "ok") << "after kill " << k;
    const auto stored = storedAttemptsOfTrial(after.handle(), trial);
    EXPECT_GE(stored.size(), committed_before + reported) << "a committed attempt was lost (kill " << k << ")";
    EXPECT_LE(stored.size(), committed_before + reported + 1) << "kill " << k;
    // Each attempt against what its writer gave it (the rule, not a column the writer also
    // wrote), counted from the sample rows stored for it.
    for (const auto& [id, a] : stored)
    {
      EXPECT_EQ(a.sample_rows, samplesOfAttempt(int(a.attempt_index)))
          << "attempt " << id << " lost samples (kill " << k << ")";
      EXPECT_EQ(a.declared_samples, a.sample_rows) << "attempt " << id << " (kill " << k << ")";
      EXPECT_EQ(a.accounting_rows, 1) << "attempt " << id << " without its accounting (kill " << k << ")";
    }
    EXPECT_EQ(after.counts().attempts, stored.size());
    committed_before = stored.size();
  }
  EXPECT_GT(committed_before, 0u);
}

TEST(ExperienceStore, CountsAreTheRowsStored)
{
  TempDir dir;
  SqliteExperienceStore store(dir.file("counts.db"));
  const int64_t trial = newTrial(store);
  store.recordAttempt(attempt(trial, "low_torque", 2.0, 1.0, 30, 5.0));
  store.recordAttempt(attempt(trial, "low_torque", 1.0, 0.5, 20, 5.0));
  EXPECT_EQ(store.counts().samples, 50u);
  // Rows that go missing behind the store's back (another program, a broken writer) must show
  // in the counts: they are read from the rows, not from what the attempts declared.
  ASSERT_EQ(sqlite3_exec(store.handle(), "DELETE FROM samples WHERE seq >= 25", nullptr, nullptr, nullptr), SQLITE_OK);
  SqliteExperienceStore other(dir.file("counts.db"));
  EXPECT_EQ(other.counts().samples, 45u);
  EXPECT_EQ(other.counts().attempts, 2u);
  EXPECT_EQ(other.counts().trials, 1u);
}

// Writer processes that create and write one new file at the same moment all succeed, and
// every attempt of every writer is stored, each with all of its sample rows.
TEST(ExperienceStore, ConcurrentWritersAllSucceed)
{
  TempDir dir;
  const std::string path = dir.file("same.db");
  constexpr int kWriters = 4;
  constexpr int kAttempts = 15;
  int start_pipe[2];
  ASSERT_EQ(pipe(start_pipe), 0);
  std::vector<pid_t> children;
  for (int w = 0; w < kWriters; ++w)
  {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      close(start_pipe[1]);
      char go;
      if (read(start_pipe[0], &go, 1) != 0)  // returns 0 when the parent closes its end: all start
        _exit(5);
      try
      {
        SqliteExperienceStore writer(path);
        writer.declareTask("tighten", 0.05, { "wrist", "elbow" });
        const int64_t trial = writer.beginTrial({ "writer_" + std::to_string(w), "tighten", "C", "needle", 7, w });
        for (int i = 0; i < kAttempts; ++i)
        {
          AttemptRecord a = attempt(trial, i % 2 ? "high_torque" : "low_torque", 2.0, 1.0, samplesOfAttempt(i), 9.0);
          a.attempt_index = i;
          const int64_t id = writer.recordAttempt(a);
          writer.recordAccounting(id, false);
        }
        writer.endTrial(trial, true, "", 0, 10.0);
        _exit(0);
      }
      catch (const std::exception& e)
      {
        std::fprintf(stderr, "writer %d: %s\n", w, e.what());
        _exit(3);
      }
    }
    children.push_back(child);
  }
  close(start_pipe[0]);
  close(start_pipe[1]);  // releases every writer at once
  for (int w = 0; w < kWriters; ++w)
  {
    int status = 0;
    ASSERT_EQ(waitpid(children[size_t(w)], &status, 0), children[size_t(w)]);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "writer " << w << " failed (exit status " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1) << ")";
  }

  SqliteExperienceStore after(path);
  ASSERT_EQ(after.integrityCheck(), "ok");
  sqlite3* db = after.handle();
  int64_t expected_samples = 0;
  for (int w = 0; w < kWriters; ++w)
  {
    const int64_t trial = queryInt(db, "SELECT id FROM trials WHERE run = 'writer_" + std::to_string(w) +
                                           "' AND trial_index = " + std::to_string(w));
    ASSERT_GT(trial, 0) << "the trial of writer " << w << " is not stored";
    const auto stored = storedAttemptsOfTrial(db, trial);
    EXPECT_EQ(stored.size(), size_t(kAttempts)) << "writer " << w;
    std::set<int64_t> indexes;
    for (const auto& [id, a] : stored)
    {
      indexes.insert(a.attempt_index);
      EXPECT_EQ(a.sample_rows, samplesOfAttempt(int(a.attempt_index)))
          << "writer " << w << ", attempt " << a.attempt_index << " (id " << id << ")";
      expected_samples += samplesOfAttempt(int(a.attempt_index));
    }
    EXPECT_EQ(indexes.size(), size_t(kAttempts)) << "writer " << w << ": an attempt is missing or doubled";
    EXPECT_EQ(queryInt(db, "SELECT count(*) FROM trial_results WHERE trial_id = " + std::to_string(trial)), 1)
        << "writer " << w;
  }
  EXPECT_EQ(after.counts().attempts, uint64_t(kWriters * kAttempts));
  EXPECT_EQ(after.counts().samples, uint64_t(expected_samples));
}

namespace
{
/// Rows of every table that commit() writes, to show that a refused commit wrote nothing.
struct RowCounts
{
  int64_t attempts, samples, bins, accounting, offsets, results;
  bool operator==(const RowCounts& o) const
  {
    return attempts == o.attempts && samples == o.samples && bins == o.bins && accounting == o.accounting &&
           offsets == o.offsets && results == o.results;
  }
};

std::ostream& operator<<(std::ostream& os, const RowCounts& r)
{
  return os << "attempts " << r.attempts << ", samples " << r.samples << ", bins " << r.bins << ", accounting "
            << r.accounting << ", offsets " << r.offsets << ", results " << r.results;
}

RowCounts rowCounts(sqlite3* db)
{
  return { queryInt(db, "SELECT count(*) FROM attempts"),      queryInt(db, "SELECT count(*) FROM samples"),
           queryInt(db, "SELECT count(*) FROM effort_bins"),   queryInt(db, "SELECT count(*) FROM attempt_accounting"),
           queryInt(db, "SELECT count(*) FROM state_offsets"), queryInt(db, "SELECT count(*) FROM trial_results") };
}

/// Everything one commit can hold: `a` (counted) in its trial, the decision of an earlier
/// attempt, the trial's offset and its result.
AttemptCommit fullCommit(const AttemptRecord& a, int64_t earlier_attempt_id, double offset, const TrialResult& result)
{
  AttemptCommit c;
  c.trial_id = a.trial_id;
  c.attempt = &a;
  c.attempt_counted = true;
  c.earlier_decisions = { { earlier_attempt_id, false } };
  c.state_offset = offset;
  c.trial_result = result;
  return c;
}

/// The message of the ExperienceStoreError that `commit` throws ("" if it does not throw).
std::string commitError(ExperienceStore& store, const AttemptCommit& commit)
{
  try
  {
    store.commit(commit);
  }
  catch (const ExperienceStoreError& e)
  {
    return e.what();
  }
  return "";
}

}  // namespace

// The attempt, its accounting, the earlier decisions, the trial's offset and its result are one
// transaction: a failure while writing the last of them leaves none of them stored.
TEST(ExperienceStore, ACommitIsStoredWhollyOrNotAtAll)
{
  TempDir dir;
  SqliteExperienceStore store(dir.file("atomic.db"));
  const int64_t trial = newTrial(store);
  AttemptRecord switched =
      attempt(trial, "low_torque", 2.0, 1.5, 10, 4.0, AttemptOutcome::CONDITION_FIRED, ReattemptCause::STRATEGY_SWITCH);
  const int64_t switched_id = store.recordAttempt(switched);
  const RowCounts before = rowCounts(store.handle());

  AttemptRecord last =
      attempt(trial, "high_torque", 1.5, 0.0, 25, 8.0, AttemptOutcome::TASK_COMPLETE, ReattemptCause::COUNTED);
  last.attempt_index = 1;
  const AttemptCommit c = fullCommit(last, switched_id, 0.25, TrialResult { true, "", 1, 12.0 });

  // A failure SQLite reports while the trial's result is written (the last part written).
  ASSERT_EQ(sqlite3_exec(store.handle(),
                         "CREATE TRIGGER fail_results BEFORE INSERT ON trial_results "
                         "BEGIN SELECT RAISE(ABORT, 'injected failure'); END",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  EXPECT_THAT(commitError(store, c), HasSubstr("injected failure"));
  EXPECT_EQ(rowCounts(store.handle()), before) << "a part of the failed commit was stored";
  // The store's own view did not follow the failed commit either.
  EXPECT_TRUE(store.effortProfile({ trial, true }, "tighten", "high_torque", -10, 10).empty());
  EXPECT_EQ(store.progress({ trial, true }, "tighten", "high_torque").productive_attempts, 0);

  ASSERT_EQ(sqlite3_exec(store.handle(), "DROP TRIGGER fail_results", nullptr, nullptr, nullptr), SQLITE_OK);
  const int64_t id = store.commit(c);
  EXPECT_GT(id, switched_id);
  const RowCounts after = rowCounts(store.handle());
  EXPECT_EQ(after.attempts, before.attempts + 1);
  EXPECT_EQ(after.samples, before.samples + 25);
  EXPECT_EQ(after.accounting, before.accounting + 2);
  EXPECT_EQ(after.offsets, 1);
  EXPECT_EQ(after.results, 1);
  EXPECT_EQ(queryInt(store.handle(),
                     "SELECT counted FROM attempt_accounting WHERE attempt_id = " + std::to_string(switched_id)),
            0);
  EXPECT_EQ(queryInt(store.handle(), "SELECT counted FROM attempt_accounting WHERE attempt_id = " + std::to_string(id)),
            1);
  EXPECT_EQ(
      queryInt(store.handle(), "SELECT counted_attempts FROM trial_results WHERE trial_id = " + std::to_string(trial)),
      1);
}

// Everything is validated before anything is written: each bad commit names what is wrong and
// leaves every table as it was.
TEST(ExperienceStore, ACommitIsValidatedBeforeAnythingIsWritten)
{
  SqliteExperienceStore store(":memory:");
  const int64_t trial = newTrial(store);
  const int64_t other_trial = newTrial(store, 1);
  const int64_t decided = store.recordAttempt(attempt(trial, "low_torque", 2.0, 1.5, 10, 4.0));
  store.recordAccounting(decided, true);
  const int64_t pending = store.recordAttempt(attempt(trial, "low_torque", 1.5, 1.0, 10, 4.0));
  const int64_t of_other_trial = store.recordAttempt(attempt(other_trial, "low_torque", 1.5, 1.0, 10, 4.0));
  store.recordStateOffset(other_trial, 0.5);
  store.endTrial(other_trial, false, "attempts exhausted", 3, 20.0);
  const RowCounts before = rowCounts(store.handle());
  const double nan = std::nan("");

  AttemptRecord good = attempt(trial, "low_torque", 1.0, 0.5, 10, 4.0);
  auto withAttempt = [&](const AttemptRecord& a)
  {
    AttemptCommit c = fullCommit(a, pending, 0.1, TrialResult { true, "", 2, 9.0 });
    c.trial_id = trial;  // even when the case gave the attempt another trial
    return c;
  };
  struct Case
  {
    std::string what;
    AttemptCommit commit;
    std::string expected;
  };
  std::vector<Case> cases;
  std::vector<std::unique_ptr<AttemptRecord>> owned;  // the attempts the cases point to
  auto variant = [&](auto change)
  {
    owned.push_back(std::make_unique<AttemptRecord>(good));
    change(*owned.back());
    return withAttempt(*owned.back());
  };
  cases.push_back({ "a NaN sample state", variant([&](AttemptRecord& a) { a.samples[2].state = nan; }),
                    "sample 2 has a non-finite task state" });
  cases.push_back({ "an infinite start state", variant([](AttemptRecord& a) { a.start_state = INFINITY; }),
                    "start_state is not finite" });
  cases.push_back(
      { "a NaN end state", variant([&](AttemptRecord& a) { a.end_state = nan; }), "end_state is not finite" });
  cases.push_back(
      { "a NaN duration", variant([&](AttemptRecord& a) { a.duration_s = nan; }), "duration_s is not finite" });
  cases.push_back({ "a NaN sample time", variant([&](AttemptRecord& a) { a.samples[3].t_s = nan; }),
                    "sample 3 has a non-finite t_s" });
  cases.push_back(
      { "an attempt of another trial", variant([&](AttemptRecord& a) { a.trial_id = other_trial; }),
        "names trial " + std::to_string(other_trial) + ", but the commit is for trial " + std::to_string(trial) });
  {
    AttemptCommit c = withAttempt(good);
    c.earlier_decisions = { { decided, false } };
    cases.push_back({ "a second decision", c, "attempt " + std::to_string(decided) + " is already decided" });
  }
  {
    AttemptCommit c = withAttempt(good);
    c.earlier_decisions = { { pending, false }, { pending, true } };
    cases.push_back({ "one attempt decided twice", c, "decides attempt " + std::to_string(pending) + " twice" });
  }
  {
    AttemptCommit c = withAttempt(good);
    c.earlier_decisions = { { 9999, false } };
    cases.push_back({ "an unknown attempt", c, "attempt 9999 does not exist" });
  }
  {
    AttemptCommit c = withAttempt(good);
    c.earlier_decisions = { { of_other_trial, false } };
    cases.push_back({ "an attempt of another trial decided", c,
                      "attempt " + std::to_string(of_other_trial) + " is of trial " + std::to_string(other_trial) });
  }
  {
    AttemptCommit c = withAttempt(good);
    c.state_offset = nan;
    cases.push_back({ "a NaN offset", c, "state offset of trial " + std::to_string(trial) + " is not finite" });
  }
  {
    AttemptCommit c = withAttempt(good);
    c.trial_result->duration_s = nan;
    cases.push_back({ "a NaN trial duration", c, "duration_s of the result of trial " + std::to_string(trial) });
  }
  {
    AttemptCommit c;
    c.trial_id = trial;
    c.attempt_counted = true;
    cases.push_back({ "accounting without an attempt", c, "attempt_counted without an attempt" });
  }
  {
    AttemptCommit c;
    c.attempt = &good;
    cases.push_back({ "no trial", c, "trial 0" });
  }
  {
    AttemptCommit c;
    c.trial_id = other_trial;
    c.state_offset = 0.2;
    cases.push_back({ "a second offset", c, "trial " + std::to_string(other_trial) + " already has a state offset" });
  }
  {
    AttemptCommit c;
    c.trial_id = other_trial;
    c.trial_result = TrialResult { true, "", 1, 1.0 };
    cases.push_back({ "a second result", c, "trial " + std::to_string(other_trial) + " has already ended" });
  }
  {
    AttemptCommit c = variant([&](AttemptRecord& a) { a.trial_id = other_trial; });
    c.trial_id = other_trial;
    c.attempt_counted.reset();
    c.earlier_decisions.clear();
    c.state_offset.reset();
    c.trial_result.reset();
    cases.push_back(
        { "an attempt after the trial ended", c, "trial " + std::to_string(other_trial) + " has already ended" });
  }
  for (const Case& k : cases)
  {
    EXPECT_THAT(commitError(store, k.commit), HasSubstr(k.expected)) << k.what;
    EXPECT_EQ(rowCounts(store.handle()), before) << k.what << ": something was written";
  }
  // The good commit itself is accepted.
  EXPECT_GT(store.commit(withAttempt(good)), 0);
}

// An attempt whose task state was unknown is recorded with its state marked unknown: no state
// is invented, its efforts are kept raw, and it adds nothing to effort bins or progress rates.
TEST(ExperienceStore, AnAttemptOfUnknownStateIsRecordedAsUnknown)
{
  TempDir dir;
  const std::string path = dir.file("unknown.db");
  int64_t trial = 0;
  int64_t unknown_id = 0;
  {
    SqliteExperienceStore store(path);
    trial = newTrial(store);
    AttemptRecord a = attempt(trial, "low_torque", 2.0, 1.0, 30, 40.0, AttemptOutcome::STRATEGY_FINISHED,
                              ReattemptCause::NOT_COUNTED, 6.0);
    a.state_known = false;
    a.start_state = std::nan("");  // what an estimator that failed left behind: never stored
    a.end_state = INFINITY;
    for (size_t i = 0; i < a.samples.size(); ++i)
      a.samples[i].state = i % 2 ? std::nan("") : 1.5;
    unknown_id = store.recordAttempt(a);
    store.recordAttempt(attempt(trial, "low_torque", 1.0, 0.5, 20, 5.0));

    const StrategyProgress p = store.progress({ trial, true }, "tighten", "low_torque");
    EXPECT_EQ(p.unknown_state_attempts, 1);
    EXPECT_EQ(p.productive_attempts, 1);
    EXPECT_NEAR(p.productive_duration_s, 4.0, 1e-12);  // the unknown attempt's 6 s are not in the rate
    EXPECT_NEAR(p.productive_progress, 0.5, 1e-12);
    // Its 40 N·m never reach the bins: only the known attempt's 5 N·m.
    EXPECT_NEAR(maxWrist(store.effortProfile({ trial, true }, "tighten", "low_torque", -10, 10)), 5.0, 1e-9);
    EXPECT_EQ(store.counts().samples, 50u);
  }
  SqliteExperienceStore reopened(path);
  sqlite3* db = reopened.handle();
  const std::string row = "FROM attempts WHERE id = " + std::to_string(unknown_id);
  EXPECT_EQ(queryInt(db, "SELECT state_known " + row), 0);
  EXPECT_EQ(queryInt(db, "SELECT start_state IS NULL AND end_state IS NULL " + row), 1);
  const std::string samples = "FROM samples WHERE attempt_id = " + std::to_string(unknown_id);
  EXPECT_EQ(queryInt(db, "SELECT count(*) " + samples), 30);
  EXPECT_EQ(queryInt(db, "SELECT count(*) " + samples + " AND state IS NOT NULL"), 0);
  EXPECT_EQ(queryInt(db, "SELECT count(*) " + samples + " AND state_known = 0"), 30);
  EXPECT_EQ(queryInt(db, "SELECT count(*) " + samples + " AND length(effort) = 16"), 30);  // efforts kept
  EXPECT_EQ(queryInt(db, "SELECT count(*) FROM effort_bins WHERE attempt_id = " + std::to_string(unknown_id)), 0);
  // A new connection reads the same meaning from the rows.
  const StrategyProgress p = reopened.progress({ trial, true }, "tighten", "low_torque");
  EXPECT_EQ(p.unknown_state_attempts, 1);
  EXPECT_EQ(p.productive_attempts, 1);
  EXPECT_NEAR(maxWrist(reopened.effortProfile({ trial, true }, "tighten", "low_torque", -10, 10)), 5.0, 1e-9);
}

// An attempt stopped because a sensor failed tells nothing about its strategy: it is stored
// (with its outcome) but is neither productive nor failed progress, in this connection's cache
// and in a new connection reading the rows.
TEST(ExperienceStore, ASensorFaultAttemptIsNotEvidenceAboutTheStrategy)
{
  TempDir dir;
  const std::string path = dir.file("sensor_fault.db");
  int64_t trial = 0;
  {
    SqliteExperienceStore store(path);
    trial = newTrial(store);
    store.recordAttempt(attempt(trial, "low_torque", 1.0, 1.2, 10, 5.0, AttemptOutcome::SENSOR_FAULT,
                                ReattemptCause::NOT_COUNTED, 3.0));
    store.recordAttempt(attempt(trial, "low_torque", 1.2, 1.7, 20, 5.0));
    const StrategyProgress p = store.progress({ trial, true }, "tighten", "low_torque");
    EXPECT_EQ(p.productive_attempts, 1);
    EXPECT_EQ(p.failed_attempts, 0);
    EXPECT_NEAR(p.productive_duration_s, 4.0, 1e-12);
  }
  SqliteExperienceStore reopened(path);
  EXPECT_EQ(queryInt(reopened.handle(), "SELECT count(*) FROM attempts WHERE outcome = 'sensor_fault'"), 1);
  const StrategyProgress p = reopened.progress({ trial, true }, "tighten", "low_torque");
  EXPECT_EQ(p.productive_attempts, 1);
  EXPECT_EQ(p.failed_attempts, 0);
}

// The schema itself refuses a NULL state that is not flagged unknown, and a state on an attempt
// flagged unknown: a NaN can never become a silent NULL.
TEST(ExperienceStore, TheSchemaRefusesUnflaggedNullStates)
{
  SqliteExperienceStore store(":memory:");
  const int64_t trial = newTrial(store);
  const int64_t known = store.recordAttempt(attempt(trial, "low_torque", 2.0, 1.0, 3, 4.0));
  AttemptRecord u = attempt(trial, "low_torque", 2.0, 1.0, 3, 4.0);
  u.state_known = false;
  const int64_t unknown = store.recordAttempt(u);
  sqlite3* db = store.handle();
  auto refused = [&](const std::string& sql)
  {
    const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
    return rc == SQLITE_CONSTRAINT || (rc & 0xff) == SQLITE_CONSTRAINT;
  };
  const std::string columns =
      "INSERT INTO attempts(trial_id, attempt_index, task, strategy, parameter, params, "
      "start_state, end_state, state_known, outcome, ended_by, reason, cause, started_at_s, "
      "duration_s, sample_count) VALUES(" +
      std::to_string(trial) + ", 9, 'tighten', 'low_torque', 0, '', ";
  const std::string rest = ", 'halted', '', '', 'not_counted', 0, 1, 0)";
  EXPECT_TRUE(refused(columns + "NULL, 1.0, 1" + rest)) << "a known attempt without a start state";
  EXPECT_TRUE(refused(columns + "1.0, NULL, 1" + rest)) << "a known attempt without an end state";
  EXPECT_TRUE(refused(columns + "1.0, 1.0, 0" + rest)) << "an unknown attempt with states";
  EXPECT_TRUE(refused(columns + "9e999, 1.0, 1" + rest)) << "an infinite state";
  EXPECT_TRUE(refused(columns + "NULL, NULL, 2" + rest)) << "a flag that is neither 0 nor 1";
  EXPECT_FALSE(refused(columns + "NULL, NULL, 0" + rest)) << "a properly flagged unknown attempt";
  // Each sample row carries its attempt's flag: the row's own CHECK holds the rule.
  auto sample = [&](int64_t id, int seq, const char* state, int state_known)
  {
    return "INSERT INTO samples(attempt_id, seq, t_s, state, state_known, effort) VALUES(" + std::to_string(id) + ", " +
           std::to_string(seq) + ", 0, " + state + ", " + std::to_string(state_known) + ", x'00')";
  };
  EXPECT_TRUE(refused(sample(known, 100, "NULL", 1))) << "a NULL sample state flagged known (a NaN bound)";
  EXPECT_TRUE(refused(sample(unknown, 100, "1.0", 0))) << "a sample state flagged unknown";
  EXPECT_TRUE(refused(sample(known, 100, "9e999", 1))) << "an infinite sample state";
  EXPECT_TRUE(refused(sample(known, 100, "1.0", 2))) << "a flag that is neither 0 nor 1";
  EXPECT_FALSE(refused(sample(known, 100, "1.0", 1)));
  EXPECT_FALSE(refused(sample(unknown, 100, "NULL", 0)));
  EXPECT_TRUE(refused("UPDATE samples SET state = NULL, state_known = 0 WHERE attempt_id = " + std::to_string(known)))
      << "a recorded sample's flag changed";
  EXPECT_TRUE(refused("UPDATE attempts SET state_known = 0, start_state = NULL, end_state = NULL WHERE id = " +
                      std::to_string(known)))
      << "a recorded attempt's flag changed";
  EXPECT_TRUE(refused("INSERT INTO effort_bins(attempt_id, bin, samples, max_abs_effort) VALUES(" +
                      std::to_string(unknown) + ", 7, 1, x'00')"))
      << "an effort bin of an unknown attempt";
}

namespace
{
/// Every row of `sql`'s result, one line each, every value exactly (reals to 17 digits, blobs
/// in hex), so two dumps are equal only when the rows are.
std::string dumpRows(sqlite3* db, const std::string& sql)
{
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql << ": " << sqlite3_errmsg(db);
  std::string out;
  while (sqlite3_step(st) == SQLITE_ROW)
  {
    for (int c = 0; c < sqlite3_column_count(st); ++c)
    {
      char buf[64];
      switch (sqlite3_column_type(st, c))
      {
        case SQLITE_NULL:
          out += "NULL";
          break;
        case SQLITE_INTEGER:
          out += std::to_string(sqlite3_column_int64(st, c));
          break;
        case SQLITE_FLOAT:
          std::snprintf(buf, sizeof(buf), "%.17g", sqlite3_column_double(st, c));
          out += buf;
          break;
        case SQLITE_BLOB:
        {
          const auto* bytes = static_cast<const unsigned char*>(sqlite3_column_blob(st, c));
          out += "x'";
          for (int i = 0; i < sqlite3_column_bytes(st, c); ++i)
          {
            std::snprintf(buf, sizeof(buf), "%02x", bytes[i]);
            out += buf;
          }
          out += "'";
          break;
        }
        default:
          out += "'" + std::string(reinterpret_cast<const char*>(sqlite3_column_text(st, c))) + "'";
      }
      out += c + 1 < sqlite3_column_count(st) ? "|" : "\n";
    }
  }
  sqlite3_finalize(st);
  return out;
}

/// A version-1 store as an older adaptive_bt left it (test/data/experience_store_v1.sql: two
/// trials, three attempts, one of them with an infinite end state and sample state).
void writeVersion1Store(const std::string& path)
{
  std::ifstream in(std::string(ABT_TEST_DATA_DIR) + "/experience_store_v1.sql");
  ASSERT_TRUE(in) << "cannot read " << ABT_TEST_DATA_DIR << "/experience_store_v1.sql";
  const std::string sql((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* err = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << (err ? err : "");
  sqlite3_free(err);
  sqlite3_close(db);
}

int64_t userVersion(const std::string& path)
{
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  const int64_t v = queryInt(db, "PRAGMA user_version");
  sqlite3_close(db);
  return v;
}

}  // namespace

// A version-1 file opened writable is migrated to version 2 in one transaction: every row
// survives with its ids and its meaning; states that were not finite become unknown.
TEST(ExperienceStore, MigratesAVersion1StoreKeepingEveryRow)
{
  TempDir dir;
  const std::string path = dir.file("v1.db");
  writeVersion1Store(path);
  ASSERT_EQ(userVersion(path), 1);
  std::map<std::string, std::string> before;
  const std::vector<std::pair<std::string, std::string>> unchanged_tables = {
    { "meta", "key NOT IN ('schema_version', 'migrated_from_1_utc') ORDER BY key" },
    { "tasks", "1 ORDER BY task" },
    { "trials", "1 ORDER BY id" },
    { "trial_results", "1 ORDER BY trial_id" },
    { "state_offsets", "1 ORDER BY trial_id" },
    { "attempt_accounting", "1 ORDER BY attempt_id" },
  };
  const std::string v1_attempt_columns =
      "id, trial_id, attempt_index, task, strategy, parameter, params, start_state, end_state, outcome, ended_by, "
      "reason, cause, started_at_s, duration_s, sample_count";
  const std::string v1_other_attempt_columns =
      "id, trial_id, attempt_index, task, strategy, parameter, params, "
      "outcome, ended_by, reason, cause, started_at_s, duration_s, "
      "sample_count";
  std::string known_attempts_before, attempt20_before, known_samples_before, samples20_before, known_bins_before;
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    for (const auto& [table, where] : unchanged_tables)
      before[table] = dumpRows(db, "SELECT * FROM " + table + " WHERE " + where);
    known_attempts_before = dumpRows(db, "SELECT " + v1_attempt_columns + " FROM attempts WHERE id != 20 ORDER BY id");
    attempt20_before = dumpRows(db, "SELECT " + v1_other_attempt_columns + " FROM attempts WHERE id = 20");
    known_samples_before = dumpRows(db,
                                    "SELECT attempt_id, seq, t_s, state, effort FROM samples WHERE attempt_id != 20 "
                                    "ORDER BY attempt_id, seq");
    samples20_before =
        dumpRows(db, "SELECT attempt_id, seq, t_s, effort FROM samples WHERE attempt_id = 20 ORDER BY seq");
    known_bins_before = dumpRows(db, "SELECT * FROM effort_bins WHERE attempt_id != 20 ORDER BY attempt_id, bin");
    sqlite3_close(db);
  }
  ASSERT_FALSE(known_samples_before.empty());

  {
    SqliteExperienceStore store(path);
    EXPECT_EQ(store.integrityCheck(), "ok");
    sqlite3* db = store.handle();
    EXPECT_EQ(queryInt(db, "PRAGMA user_version"), 2);
    EXPECT_EQ(dumpRows(db, "SELECT value FROM meta WHERE key = 'schema_version'"), "'2'\n");
    for (const auto& [table, where] : unchanged_tables)
      EXPECT_EQ(dumpRows(db, "SELECT * FROM " + table + " WHERE " + where), before[table]) << table;
    EXPECT_EQ(dumpRows(db, "SELECT " + v1_attempt_columns + " FROM attempts WHERE id != 20 ORDER BY id"),
              known_attempts_before);
    EXPECT_EQ(dumpRows(db, "SELECT state_known FROM attempts ORDER BY id"), "1\n1\n0\n");
    // Attempt 20's end state was infinite: its state was unknown, so none of its states stay.
    EXPECT_EQ(dumpRows(db, "SELECT " + v1_other_attempt_columns + " FROM attempts WHERE id = 20"), attempt20_before);
    EXPECT_EQ(dumpRows(db, "SELECT start_state, end_state FROM attempts WHERE id = 20"), "NULL|NULL\n");
    EXPECT_EQ(dumpRows(db,
                       "SELECT attempt_id, seq, t_s, state, effort FROM samples WHERE attempt_id != 20 "
                       "ORDER BY attempt_id, seq"),
              known_samples_before);
    EXPECT_EQ(dumpRows(db, "SELECT attempt_id, seq, t_s, effort FROM samples WHERE attempt_id = 20 ORDER BY seq"),
              samples20_before);
    EXPECT_EQ(queryInt(db, "SELECT count(*) FROM samples WHERE attempt_id = 20 AND state IS NOT NULL"), 0);
    EXPECT_EQ(dumpRows(db, "SELECT attempt_id, state_known, count(*) FROM samples GROUP BY 1, 2 ORDER BY 1"),
              "10|1|3\n11|1|2\n20|0|2\n");
    EXPECT_EQ(dumpRows(db, "SELECT * FROM effort_bins WHERE attempt_id != 20 ORDER BY attempt_id, bin"),
              known_bins_before);
    EXPECT_EQ(queryInt(db, "SELECT count(*) FROM effort_bins WHERE attempt_id = 20"), 0);
    EXPECT_EQ(dumpRows(db,
                       "SELECT name FROM sqlite_master WHERE type = 'index' AND name LIKE 'attempts_by%' "
                       "ORDER BY name"),
              "'attempts_by_task_strategy'\n'attempts_by_trial'\n");
    EXPECT_EQ(dumpRows(db, "PRAGMA foreign_key_check"), "");
    EXPECT_EQ(queryInt(db, "SELECT count(*) FROM sqlite_master WHERE name LIKE '%v1%' OR name LIKE '%v2%'"), 0)
        << "a table of the migration was left behind";

    // The queries read the migrated rows with their old meaning (offsets included).
    EXPECT_EQ(store.counts().trials, 2u);
    EXPECT_EQ(store.counts().attempts, 3u);
    EXPECT_EQ(store.counts().samples, 7u);
    const StrategyProgress low = store.progress({ 8, true }, "tighten", "low_torque");
    EXPECT_EQ(low.productive_attempts, 1);
    EXPECT_NEAR(low.productive_progress, 2.0, 1e-12);
    EXPECT_EQ(low.unknown_state_attempts, 1);
    EXPECT_EQ(low.switch_attempts, 0);
    // high_torque's bin 170 (raw s = 8.5..8.55) reads at s ≈ 0 with trial 3's offset 8.5.
    EXPECT_NEAR(maxWrist(store.effortProfile({ 3, true }, "tighten", "high_torque", -0.01, 0.06)), 19.0, 1e-12);
    EXPECT_EQ(store.jointNames("press"), (std::vector<std::string> { "wrist" }));
    // New rows continue the ids.
    EXPECT_GT(store.recordAttempt(attempt(8, "high_torque", 1.0, 0.5, 4, 3.0)), 20);
    EXPECT_GT(store.beginTrial({ "run", "tighten", "C", "needle_1", 9, 2 }), 8);
  }
  // Opening it again finds version 2 and changes nothing.
  SqliteExperienceStore again(path);
  EXPECT_EQ(again.counts().attempts, 4u);
  EXPECT_EQ(again.integrityCheck(), "ok");
}

// A read-only open cannot migrate: it refuses a version-1 file, says how to migrate it, and
// leaves the file as it was.
TEST(ExperienceStore, AReadOnlyOpenOfAVersion1StoreSaysHowToMigrate)
{
  TempDir dir;
  const std::string path = dir.file("v1.db");
  writeVersion1Store(path);
  SqliteExperienceStore::Options read_only;
  read_only.read_only = true;
  try
  {
    SqliteExperienceStore store(path, read_only);
    FAIL() << "a version-1 store opened read-only";
  }
  catch (const ExperienceStoreError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("schema version 1"));
    EXPECT_THAT(e.what(), HasSubstr("experience migrate " + path));
  }
  EXPECT_EQ(userVersion(path), 1);
}
