// The run report (tools/report): the attempt table from a recorded trial, the limits from the
// attempts' recorded parameters, the timeline export, the plot through its child process, and
// the messages for a missing store, an unknown trial and a failing plot.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/temp_dir.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "adaptive_bt/report/report_documents.h"
#include "adaptive_bt/report/run_report_writer.h"
#include "adaptive_bt/report/trial_record.h"

using namespace adaptive_bt;
using namespace adaptive_bt::report;
using ::testing::HasSubstr;
using TempDir = abt_test::TempDir;
namespace fs = std::filesystem;

namespace
{

/// An attempt of the needle-valve task on joints (joint5, joint6) whose joint6 effort ramps
/// linearly from 0 to `peak6_nm` over `samples` samples (joint5 stays at -0.5 N·m).
AttemptRecord attempt(int64_t trial, int index, const std::string& strategy, const std::string& params, double peak6_nm,
                      AttemptOutcome outcome, const std::string& ended_by, ReattemptCause cause, double started_at_s,
                      double duration_s, int samples = 11)
{
  AttemptRecord a;
  a.trial_id = trial;
  a.attempt_index = index;
  a.task = "tighten";
  a.strategy = strategy;
  a.params = params;
  a.start_state = 12.0 - index;
  a.end_state = 11.5 - index;
  a.outcome = outcome;
  a.ended_by = ended_by;
  a.reason = ended_by.empty() ? "the strategy finished its motion" : "joint6 effort over the limit | stop";
  a.cause = cause;
  a.started_at_s = started_at_s;
  a.duration_s = duration_s;
  a.joint_names = { "joint5", "joint6" };
  for (int i = 0; i < samples; ++i)
  {
    const double f = samples > 1 ? double(i) / (samples - 1) : 1.0;
    a.samples.push_back({ f * duration_s, a.start_state - 0.5 * f, { -0.5, -f * peak6_nm } });
  }
  return a;
}

const char* const kFast = "direction=-1;effort_limits_nm=2.3;joint=joint6;joints=joint6;speed_rad_s=0.6";
const char* const kStrong = "effort_limits_nm=9;4;joints=joint5;joint6;speed_rad_s=0.15";

/// A finished trial of three attempts: fast finished, fast stopped by its limit, strong done.
int64_t recordTrial(SqliteExperienceStore& store)
{
  store.declareTask("tighten", 0.02, { "joint5", "joint6" });
  TrialScope scope;
  scope.run = "report_test";
  scope.task = "tighten";
  scope.device_instance = "needle_valve";
  scope.trial_index = 4;
  const int64_t trial = store.beginTrial(scope);
  const int64_t a1 = store.recordAttempt(attempt(trial, 0, "fast", kFast, 1.15, AttemptOutcome::STRATEGY_FINISHED, "",
                                                 ReattemptCause::NOT_COUNTED, 10.0, 1.0));
  store.recordAccounting(a1, false);
  const int64_t a2 = store.recordAttempt(attempt(trial, 1, "fast", kFast, 2.346, AttemptOutcome::CONDITION_FIRED,
                                                 "effort_limit", ReattemptCause::STRATEGY_SWITCH, 11.5, 0.5));
  store.recordAccounting(a2, false);
  const int64_t a3 = store.recordAttempt(attempt(trial, 2, "strong", kStrong, 3.32, AttemptOutcome::TASK_COMPLETE,
                                                 "valve_tight", ReattemptCause::COUNTED, 12.5, 3.25));
  store.recordAccounting(a3, true);
  store.endTrial(trial, true, "", 1, 5.75);
  return trial;
}

/// recordTrial() into a new store file at `db_path`, closed again (as a finished run leaves it).
int64_t recordTrialIn(const std::string& db_path)
{
  SqliteExperienceStore store(db_path);
  return recordTrial(store);
}

std::string readAll(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(RunReport, AttemptTableFromARecordedTrial)
{
  TempDir dir;
  const int64_t trial = recordTrialIn(dir.file("run.db"));
  const TrialRecord record = readTrialRecord(dir.file("run.db"), trial);
  ASSERT_EQ(record.attempts.size(), 3u);
  EXPECT_EQ(record.attempts[2].limits.size(), 2u);  // joint5 9 N·m, joint6 4 N·m
  EXPECT_EQ(record.attempts[0].t_s.size(), 11u);
  std::string table = attemptTableMarkdown("Run report", { record });
  // The trial's start time is the store's clock: replace it for the golden text.
  const std::string started = record.started_utc;
  ASSERT_FALSE(started.empty());
  table.replace(table.find(started), started.size(), "START");
  EXPECT_EQ(table,
            "# Run report\n"
            "\n"
            "## Task `tighten`, trial " +
                std::to_string(trial) +
                "\n"
                "\n"
                "Run `report_test`, trial index 4, device `needle_valve`, started START: **succeeded** after 1 "
                "counted attempt(s) of 3 in 5.8 s.\n"
                "\n"
                "| attempt | strategy | outcome | ended by | duration (s) | peak effort vs limit | counted | reason |\n"
                "|---:|---|---|---|---:|---|---|---|\n"
                "| 1 | fast | strategy_finished | — | 1.00 | joint6 1.15 / 2.30 N·m (50 %) | no | the strategy "
                "finished its motion |\n"
                "| 2 | fast | condition_fired | effort_limit | 0.50 | joint6 2.35 / 2.30 N·m (102 %) | no | joint6 "
                "effort over the limit \\| stop |\n"
                "| 3 | strong | task_complete | valve_tight | 3.25 | joint6 3.32 / 4.00 N·m (83 %) | yes | joint6 "
                "effort over the limit \\| stop |\n");
}

TEST(RunReport, LimitingJointAndTimelineExport)
{
  TempDir dir;
  const int64_t trial = recordTrialIn(dir.file("run.db"));
  const TrialRecord record = readTrialRecord(dir.file("run.db"), trial);
  // joint5 is at 0.5 of 9 N·m under strong; joint6 reaches 102 % of fast's limit.
  EXPECT_EQ(limitingJoint(record, record.attempts[2]), "joint6");
  EXPECT_EQ(trialLimitingJoint(record), "joint6");
  EXPECT_DOUBLE_EQ(peakAbsEffort(record, record.attempts[1], "joint6"), 2.346);
  EXPECT_TRUE(std::isnan(peakAbsEffort(record, record.attempts[1], "joint9")));
  const std::string json = timelineJson("T", { record });
  EXPECT_THAT(json, HasSubstr("\"joint\":\"joint6\""));
  // The second attempt starts 1.5 s after the first; its limit is fast's 2.3 N·m and its
  // last sample is joint6's peak, negative as recorded.
  EXPECT_THAT(json,
              HasSubstr("\"attempt\":2,\"strategy\":\"fast\",\"outcome\":\"condition_fired\",\"ended_by\":"
                        "\"effort_limit\",\"counted\":false,\"start_s\":1.5,\"duration_s\":0.5,\"limit_nm\":2.3"));
  EXPECT_THAT(json, HasSubstr("-2.346]}"));
  EXPECT_THAT(json, HasSubstr("\"limit_nm\":4,"));
}

TEST(RunReport, AnAttemptWithoutStandardLimitsShowsNone)
{
  TempDir dir;
  SqliteExperienceStore store(dir.file("run.db"));
  store.declareTask("tighten", 0.02, { "joint5", "joint6" });
  TrialScope scope;
  scope.task = "tighten";
  const int64_t trial = store.beginTrial(scope);
  store.recordAttempt(
      attempt(trial, 0, "", "", 0.2, AttemptOutcome::STRATEGY_FAILED, "", ReattemptCause::COUNTED, 1.0, 0.1, 0));
  store.recordAttempt(attempt(trial, 1, "odd", "joints=joint6;effort_limits_nm=2;3", 1.0,
                              AttemptOutcome::STRATEGY_FINISHED, "", ReattemptCause::NOT_COUNTED, 2.0, 1.0));
  const TrialRecord record = readTrialRecord(dir.file("run.db"), trial);
  EXPECT_TRUE(record.attempts[0].limits.empty());
  EXPECT_TRUE(record.attempts[1].limits.empty()) << "two limits for one joint are not a limit";
  const std::string table = attemptTableMarkdown("T", { record });
  EXPECT_THAT(table, HasSubstr("| 1 | — | strategy_failed | — | 0.10 | — (no limit) | undecided |"));
  EXPECT_THAT(table, HasSubstr("**no result recorded** (the trial was cut off); 2 attempt(s) recorded, 0 counted."));
  // Without limits the trial's joint is the one with the largest effort.
  EXPECT_EQ(trialLimitingJoint(record), "joint6");
}

TEST(RunReport, BadInputsSayWhatIsWrong)
{
  TempDir dir;
  try
  {
    readTrialRecord(dir.file("missing.db"), 1);
    FAIL() << "no error for a missing store";
  }
  catch (const ReportError& ex)
  {
    EXPECT_THAT(ex.what(), HasSubstr("missing.db does not exist"));
  }
  const int64_t trial = recordTrialIn(dir.file("run.db"));
  try
  {
    readTrialRecord(dir.file("run.db"), trial + 7);
    FAIL() << "no error for an unknown trial";
  }
  catch (const ReportError& ex)
  {
    EXPECT_THAT(ex.what(), HasSubstr("no trial " + std::to_string(trial + 7) + "; it holds 1 trial(s): " +
                                     std::to_string(trial) + " (tighten, run 'report_test' #4)"));
  }
  std::ofstream(dir.file("not_a_store.db")) << "hello";
  EXPECT_THROW(readTrialRecord(dir.file("not_a_store.db"), 1), ReportError);
}

TEST(RunReport, WritesTheTableTheExportAndAValidPng)
{
  TempDir dir;
  RunReportRequest request;
  request.db_path = dir.file("run.db");
  request.trial_ids = { recordTrialIn(request.db_path) };
  request.out_dir = dir.file("report/nested");
  request.title = "A test run";
  RunReportWriter().write(request);
  EXPECT_THAT(readAll(request.out_dir + "/attempts.md"), HasSubstr("# A test run"));
  const std::string png = readAll(request.out_dir + "/timeline.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(png.size(), 10000u) << "a plot of three attempts with axes and labels is larger than this";
}

TEST(RunReport, AFailingPlotNamesItsLog)
{
  TempDir dir;
  RunReportRequest request;
  request.db_path = dir.file("run.db");
  request.trial_ids = { recordTrialIn(request.db_path) };
  request.out_dir = dir.file("report");
  std::ofstream(dir.file("bad_plot.py")) << "import sys\nsys.stderr.write('no matplotlib here\\n')\nsys.exit(3)\n";
  try
  {
    RunReportWriter(dir.file("bad_plot.py")).write(request);
    FAIL() << "no error for a plot that failed";
  }
  catch (const ReportError& ex)
  {
    EXPECT_THAT(ex.what(), HasSubstr("bad_plot.py failed (exit status 3): no matplotlib here"));
  }
  EXPECT_TRUE(fs::exists(request.out_dir + "/attempts.md")) << "the table is written before the plot";
}
