#include "adaptive_bt/report/trial_record.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"
#include "sqlite_statement.h"

namespace adaptive_bt::report
{
namespace
{
using sqlite_store::Statement;

std::vector<std::string> splitList(const std::string& text)
{
  std::vector<std::string> out;
  for (StringView piece : splitString(text, ';'))
    if (!piece.empty())
      out.emplace_back(piece);
  return out;
}

/// The values of `params` ("key=value;..." with list values "a;b" unquoted): a piece without
/// '=' continues the previous key's list.
std::string paramValue(const std::string& params, const std::string& key)
{
  std::string current_key, value;
  for (StringView piece : splitString(params, ';'))
  {
    const std::string p(piece);
    const size_t eq = p.find('=');
    if (eq != std::string::npos)
    {
      if (current_key == key)
        return value;
      current_key = p.substr(0, eq);
      value = p.substr(eq + 1);
    }
    else if (!current_key.empty())
      value += ";" + p;
  }
  return current_key == key ? value : std::string();
}

/// The safe limits the strategy's standard parameters give (none when they are missing or
/// malformed: the report then shows no limit rather than a guessed one).
std::vector<RecordedLimit> limitsFromParams(const std::string& params)
{
  const std::vector<std::string> joints = splitList(paramValue(params, "joints"));
  const std::vector<std::string> limits = splitList(paramValue(params, "effort_limits_nm"));
  std::vector<RecordedLimit> out;
  if (joints.size() != limits.size())
    return out;
  for (size_t i = 0; i < joints.size(); ++i)
  {
    try
    {
      out.push_back({ joints[i], convertFromString<double>(limits[i]) });
    }
    catch (const std::exception&)
    {
      return {};
    }
  }
  return out;
}

std::string knownTrials(sqlite3* db, const std::string& path)
{
  Statement q(db, "SELECT id, task, run, trial_index FROM trials ORDER BY id", path);
  std::string out;
  int n = 0;
  while (q.step())
  {
    if (++n <= 20)
      out += (out.empty() ? "" : ", ") + std::to_string(q.int64(0)) + " (" + q.text(1) + ", run '" + q.text(2) + "' #" +
             std::to_string(q.int64(3)) + ")";
  }
  if (n == 0)
    return "it holds no trials";
  return "it holds " + std::to_string(n) + " trial(s): " + out + (n > 20 ? ", ..." : "");
}

void readAttempts(sqlite3* db, const std::string& path, TrialRecord& trial)
{
  Statement a(db,
              "SELECT a.id, a.attempt_index, a.strategy, a.parameter, a.params, a.outcome, a.ended_by, a.reason, "
              "a.cause, acc.counted, a.started_at_s, a.duration_s FROM attempts a "
              "LEFT JOIN attempt_accounting acc ON acc.attempt_id = a.id WHERE a.trial_id = ? ORDER BY a.attempt_index",
              path);
  a.bind(1, trial.id);
  while (a.step())
  {
    RecordedAttempt r;
    r.id = a.int64(0);
    r.index = int(a.int64(1));
    r.strategy = a.text(2);
    r.parameter = a.real(3);
    r.params = a.text(4);
    r.outcome = a.text(5);
    r.ended_by = a.text(6);
    r.reason = a.text(7);
    r.cause = a.text(8);
    if (!a.isNull(9))
      r.counted = a.int64(9) != 0;
    r.started_at_s = a.real(10);
    r.duration_s = a.real(11);
    r.limits = limitsFromParams(r.params);
    trial.attempts.push_back(std::move(r));
  }
  Statement s(db,
              "SELECT s.attempt_id, s.t_s, s.effort FROM samples s JOIN attempts a ON a.id = s.attempt_id "
              "WHERE a.trial_id = ? ORDER BY a.attempt_index, s.seq",
              path);
  s.bind(1, trial.id);
  size_t k = 0;
  while (s.step())
  {
    const int64_t attempt_id = s.int64(0);
    while (k < trial.attempts.size() && trial.attempts[k].id != attempt_id)
      ++k;
    if (k == trial.attempts.size())
      throw ReportError("experience store " + path + ": a sample of trial " + std::to_string(trial.id) +
                        " names attempt " + std::to_string(attempt_id) + ", which is not among its attempts");
    trial.attempts[k].t_s.push_back(s.real(1));
    trial.attempts[k].effort_nm.push_back(s.doubles(2));
  }
}
}  // namespace

TrialRecord readTrialRecord(const std::string& db_path, int64_t trial_id)
{
  if (!std::filesystem::exists(db_path))
    throw ReportError("experience store " + db_path + " does not exist");
  SqliteExperienceStore::Options options;
  options.read_only = true;
  std::unique_ptr<SqliteExperienceStore> store;
  try
  {
    store = std::make_unique<SqliteExperienceStore>(db_path, options);
  }
  catch (const std::exception& ex)
  {
    throw ReportError(ex.what());
  }
  sqlite3* db = store->handle();
  // One read transaction: a writer committing meanwhile cannot split the trial's rows.
  sqlite_store::execSql(db, db_path, "BEGIN");
  TrialRecord trial;
  try
  {
    Statement t(db,
                "SELECT t.id, t.run, t.task, t.ablation, t.device_instance, t.trial_index, t.started_utc, "
                "r.success, r.reason, r.counted_attempts, r.duration_s, k.joint_names FROM trials t "
                "LEFT JOIN trial_results r ON r.trial_id = t.id LEFT JOIN tasks k ON k.task = t.task WHERE t.id = ?",
                db_path);
    t.bind(1, trial_id);
    if (!t.step())
      throw ReportError("experience store " + db_path + ": no trial " + std::to_string(trial_id) + "; " +
                        knownTrials(db, db_path));
    trial.id = t.int64(0);
    trial.run = t.text(1);
    trial.task = t.text(2);
    trial.ablation = t.text(3);
    trial.device_instance = t.text(4);
    trial.trial_index = int(t.int64(5));
    trial.started_utc = t.text(6);
    if (!t.isNull(7))
    {
      trial.success = t.int64(7) != 0;
      trial.result_reason = t.text(8);
      trial.counted_attempts = int(t.int64(9));
      trial.duration_s = t.real(10);
    }
    trial.joint_names = splitList(t.text(11));
    readAttempts(db, db_path, trial);
  }
  catch (...)
  {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
  return trial;
}

double peakAbsEffort(const TrialRecord& trial, const RecordedAttempt& attempt, const std::string& joint)
{
  const auto it = std::find(trial.joint_names.begin(), trial.joint_names.end(), joint);
  if (it == trial.joint_names.end())
    return std::numeric_limits<double>::quiet_NaN();
  const size_t j = size_t(it - trial.joint_names.begin());
  double peak = -1.0;  // below any |effort|: "no sample yet"
  for (const auto& efforts : attempt.effort_nm)
    if (j < efforts.size() && std::isfinite(efforts[j]))
      peak = std::max(peak, std::fabs(efforts[j]));
  return peak < 0.0 ? std::numeric_limits<double>::quiet_NaN() : peak;
}

std::string limitingJoint(const TrialRecord& trial, const RecordedAttempt& attempt)
{
  std::string best;
  double best_ratio = -1.0;
  for (const RecordedLimit& limit : attempt.limits)
  {
    const double peak = peakAbsEffort(trial, attempt, limit.joint);
    const double ratio = std::isnan(peak) ? 0.0 : peak / limit.limit_nm;
    if (ratio > best_ratio)
    {
      best_ratio = ratio;
      best = limit.joint;
    }
  }
  return best;
}

}  // namespace adaptive_bt::report
