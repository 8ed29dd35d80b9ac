// The SQLite experience store: records, queries, scoping, schema errors, concurrent access
// and crash safety (a writer killed with SIGKILL at random instants).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "adaptive_bt/experience/sqlite_experience_store.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace
{
struct TempDir
{
  fs::path path;
  TempDir()
  {
    path = fs::temp_directory_path() / ("abt_store_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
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
  EXPECT_THAT(openError(dir.file("newer.db")), HasSubstr("schema version 99, newer than this build reads (1)"));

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
// one in flight is lost), each with all of its samples.
TEST(ExperienceStore, SurvivesSigkillAtRandomInstants)
{
  TempDir dir;
  const std::string path = dir.file("crash.db");
  {
    SqliteExperienceStore init(path);
    newTrial(init);
  }
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> delay_us(0, 30000);
  constexpr int kKills = 40;
  constexpr int kSamples = 300;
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
      for (int i = 0;; ++i)
      {
        writer.recordAttempt(attempt(1, "low_torque", 2.0, 1.0, kSamples, 12.0));
        const char one = 1;  // "one more attempt committed"
        if (write(pipe_fd[1], &one, 1) != 1)
          _exit(4);
      }
    }
    close(pipe_fd[1]);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    uint64_t reported = 0;
    char buf[256];
    ssize_t got;
    while ((got = read(pipe_fd[0], buf, sizeof(buf))) > 0)
      reported += uint64_t(got);
    close(pipe_fd[0]);

    SqliteExperienceStore after(path);
    ASSERT_EQ(after.integrityCheck(), "ok") << "after kill " << k;
    const ExperienceCounts c = after.counts();
    EXPECT_GE(c.attempts, committed_before + reported) << "a committed attempt was lost (kill " << k << ")";
    EXPECT_LE(c.attempts, committed_before + reported + 1) << "kill " << k;
    EXPECT_EQ(c.samples, c.attempts * kSamples) << "an attempt lost samples (kill " << k << ")";
    committed_before = c.attempts;
  }
  EXPECT_GT(committed_before, 0u);
}
