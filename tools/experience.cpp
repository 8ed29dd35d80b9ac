// experience: inspect and export an adaptive_bt experience store.
//
//   experience check DB              integrity; prints "attempts N samples M" (rows stored)
//   experience stats DB              per task and strategy
//   experience export DB --csv DIR   trials.csv, attempts.csv, samples_<task>.csv
//   experience migrate DB            rewrites a version-1 store as version 2 (in place)
//
// A task state that was unknown (attempts.state_known = 0) is exported as an empty field, never
// as a number. Exit status: 0 fine, 1 the store fails its integrity check, 2 bad arguments or a
// file that cannot be opened as an experience store.

#include <sqlite3.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/experience/sqlite_experience_store.h"

using namespace adaptive_bt;
namespace fs = std::filesystem;

namespace
{
const char* const kUsage =
    "usage: experience check DB\n"
    "       experience stats DB\n"
    "       experience export DB --csv DIR\n"
    "       experience migrate DB\n"
    "Inspects an adaptive_bt experience store (SQLite) without modifying it; migrate rewrites a\n"
    "store of an older schema version as the current one (one transaction: all or nothing).\n";

class Query
{
public:
  Query(sqlite3* db, const char* sql)
  {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw RuntimeError(std::string("query failed: ") + sqlite3_errmsg(db));
  }
  ~Query() { sqlite3_finalize(stmt_); }
  bool next() { return sqlite3_step(stmt_) == SQLITE_ROW; }
  int64_t i(int c) const { return sqlite3_column_int64(stmt_, c); }
  double d(int c) const { return sqlite3_column_double(stmt_, c); }
  bool isNull(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
  /// The number in column `c`, or "" when it is NULL (an unknown state is not a 0).
  std::string number(int c) const { return isNull(c) ? std::string() : formatDouble(d(c)); }
  std::string s(int c) const
  {
    const unsigned char* t = sqlite3_column_text(stmt_, c);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::vector<double> doubles(int c) const
  {
    std::vector<double> v(size_t(sqlite3_column_bytes(stmt_, c)) / sizeof(double));
    if (!v.empty())
      std::memcpy(v.data(), sqlite3_column_blob(stmt_, c), v.size() * sizeof(double));
    return v;
  }
  void bind(int i, const std::string& v) { sqlite3_bind_text(stmt_, i, v.c_str(), -1, SQLITE_TRANSIENT); }

private:
  sqlite3_stmt* stmt_ = nullptr;
};

std::string csv(const std::string& field)
{
  if (field.find_first_of(",\"\n") == std::string::npos)
    return field;
  std::string out = "\"";
  for (char c : field)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// Runs `sql` (rows that are problems), prints the first ten as `describe` words them and a
/// summary line; returns how many rows there were.
int reportProblems(SqliteExperienceStore& store, const char* sql,
                   const std::function<std::string(const Query&)>& describe, const std::string& summary)
{
  Query q(store.handle(), sql);
  int problems = 0;
  while (q.next())
    if (++problems <= 10)
      std::cerr << "experience: " << store.path() << ": " << describe(q) << "\n";
  if (problems > 0)
    std::cerr << "experience: " << store.path() << ": " << problems << " " << summary << "\n";
  return problems;
}

int check(SqliteExperienceStore& store)
{
  const std::string integrity = store.integrityCheck();
  const ExperienceCounts c = store.counts();
  std::cout << "attempts " << c.attempts << " samples " << c.samples << "\n";
  if (integrity != "ok")
  {
    std::cerr << "experience: " << store.path() << " fails its integrity check: " << integrity << "\n";
    return 1;
  }
  // Each attempt against the rows stored for it: a writer that lost samples shows here.
  const int short_attempts = reportProblems(
      store,
      "SELECT a.id, a.sample_count, (SELECT count(*) FROM samples s WHERE s.attempt_id = a.id) AS stored "
      "FROM attempts a WHERE stored != a.sample_count ORDER BY a.id",
      [](const Query& q)
      {
        return "attempt " + std::to_string(q.i(0)) + " recorded " + std::to_string(q.i(1)) + " samples, but " +
               std::to_string(q.i(2)) + " are stored";
      },
      "attempt(s) do not hold the samples they recorded");
  // Each sample row carries its attempt's state_known (the schema checks the row against its
  // own flag); that the two agree is checked here.
  const int mismatched = reportProblems(
      store,
      "SELECT s.attempt_id, s.seq, s.state_known, a.state_known FROM samples s "
      "LEFT JOIN attempts a ON a.id = s.attempt_id WHERE a.state_known IS NOT s.state_known "
      "ORDER BY s.attempt_id, s.seq",
      [](const Query& q)
      {
        return "sample " + std::to_string(q.i(1)) + " of attempt " + std::to_string(q.i(0)) + " has state_known " +
               std::to_string(q.i(2)) + ", its attempt " + (q.isNull(3) ? "does not exist" : "has " + q.s(3));
      },
      "sample(s) disagree with their attempt about whether the state was known");
  return short_attempts > 0 || mismatched > 0 ? 1 : 0;
}

int migrate(const std::string& path)
{
  SqliteExperienceStore store(path);  // a writable open migrates, in one transaction
  const int from = store.schemaVersionAtOpen();
  if (from == SqliteExperienceStore::kSchemaVersion)
    std::cout << path << ": already schema version " << from << ", nothing to do\n";
  else
    std::cout << path << ": migrated from schema version " << from << " to " << SqliteExperienceStore::kSchemaVersion
              << "\n";
  return 0;
}

int stats(SqliteExperienceStore& store)
{
  sqlite3* db = store.handle();
  std::cout << "trials:\n";
  {
    Query q(db,
            "SELECT t.task, t.ablation, count(*), sum(r.success), avg(CASE WHEN r.success THEN r.duration_s END) "
            "FROM trials t LEFT JOIN trial_results r ON r.trial_id = t.id GROUP BY t.task, t.ablation "
            "ORDER BY t.task, t.ablation");
    while (q.next())
      std::cout << "  " << q.s(0) << (q.s(1).empty() ? "" : " ablation " + q.s(1)) << ": " << q.i(2) << " trials, "
                << q.i(3) << " succeeded"
                << (q.s(4).empty() ? std::string() : ", mean time of successes " + formatRounded(q.d(4)) + " s")
                << "\n";
  }
  std::cout << "attempts by task and strategy:\n";
  Query q(db,
          "SELECT a.task, a.strategy, count(*), sum(COALESCE(acc.counted, 0)), "
          "sum((SELECT count(*) FROM samples s WHERE s.attempt_id = a.id)), avg(a.duration_s), "
          "sum(a.outcome = 'task_complete'), sum(a.outcome = 'condition_fired'), sum(a.outcome = 'strategy_finished'), "
          "sum(a.outcome = 'strategy_failed'), sum(a.outcome = 'halted'), sum(a.state_known = 0), "
          "sum(a.outcome = 'sensor_fault') "
          "FROM attempts a LEFT JOIN attempt_accounting acc ON acc.attempt_id = a.id "
          "GROUP BY a.task, a.strategy ORDER BY a.task, a.strategy");
  while (q.next())
  {
    std::cout << "  " << q.s(0) << " / " << (q.s(1).empty() ? "(setup)" : q.s(1)) << ": " << q.i(2) << " attempts ("
              << q.i(3) << " counted" << (q.i(11) > 0 ? ", " + std::to_string(q.i(11)) + " of unknown state" : "")
              << "), " << q.i(4) << " samples, mean " << formatRounded(q.d(5)) << " s; "
              << "task_complete " << q.i(6) << ", condition_fired " << q.i(7) << ", strategy_finished " << q.i(8)
              << ", strategy_failed " << q.i(9) << ", halted " << q.i(10)
              << (q.i(12) > 0 ? ", sensor_fault " + std::to_string(q.i(12)) : std::string()) << "\n";
  }
  {
    Query c(db,
            "SELECT a.task, a.ended_by, count(*) FROM attempts a WHERE a.ended_by != '' GROUP BY a.task, a.ended_by "
            "ORDER BY a.task, count(*) DESC");
    bool any = false;
    while (c.next())
    {
      if (!any)
        std::cout << "conditions that ended attempts:\n";
      any = true;
      std::cout << "  " << c.s(0) << " / " << c.s(1) << ": " << c.i(2) << "\n";
    }
  }
  return 0;
}

int exportCsv(SqliteExperienceStore& store, const std::string& dir)
{
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
  {
    std::cerr << "experience: cannot create " << dir << ": " << ec.message() << "\n";
    return 2;
  }
  sqlite3* db = store.handle();
  {
    std::ofstream out(fs::path(dir) / "trials.csv");
    out << "trial_id,run,task,ablation,device_instance,seed,trial_index,started_utc,success,reason,counted_attempts,"
           "duration_s,state_offset\n";
    Query q(
        db,
        "SELECT t.id, t.run, t.task, t.ablation, t.device_instance, t.seed, t.trial_index, t.started_utc, "
        "r.success, r.reason, r.counted_attempts, r.duration_s, o.offset FROM trials t "
        "LEFT JOIN trial_results r ON r.trial_id = t.id LEFT JOIN state_offsets o ON o.trial_id = t.id ORDER BY t.id");
    while (q.next())
    {
      out << q.i(0) << "," << csv(q.s(1)) << "," << csv(q.s(2)) << "," << csv(q.s(3)) << "," << csv(q.s(4)) << ","
          << q.i(5) << "," << q.i(6) << "," << q.s(7) << "," << q.s(8) << "," << csv(q.s(9)) << "," << q.s(10) << ","
          << q.s(11) << "," << q.s(12) << "\n";
    }
  }
  {
    std::ofstream out(fs::path(dir) / "attempts.csv");
    out << "attempt_id,trial_id,attempt_index,task,strategy,parameter,params,start_state,end_state,state_known,"
           "outcome,ended_by,reason,cause,counted,started_at_s,duration_s,sample_count\n";
    Query q(db,
            "SELECT a.id, a.trial_id, a.attempt_index, a.task, a.strategy, a.parameter, a.params, a.start_state, "
            "a.end_state, a.state_known, a.outcome, a.ended_by, a.reason, a.cause, acc.counted, a.started_at_s, "
            "a.duration_s, a.sample_count "
            "FROM attempts a LEFT JOIN attempt_accounting acc ON acc.attempt_id = a.id ORDER BY a.id");
    while (q.next())
    {
      out << q.i(0) << "," << q.i(1) << "," << q.i(2) << "," << csv(q.s(3)) << "," << csv(q.s(4)) << ","
          << formatDouble(q.d(5)) << "," << csv(q.s(6)) << "," << q.number(7) << "," << q.number(8) << "," << q.i(9)
          << "," << q.s(10) << "," << csv(q.s(11)) << "," << csv(q.s(12)) << "," << q.s(13) << "," << q.s(14) << ","
          << formatDouble(q.d(15)) << "," << formatDouble(q.d(16)) << "," << q.i(17) << "\n";
    }
  }
  // One samples file per task: each task has its own joints.
  std::vector<std::pair<std::string, std::string>> tasks;
  {
    Query q(db, "SELECT task, joint_names FROM tasks ORDER BY task");
    while (q.next())
      tasks.emplace_back(q.s(0), q.s(1));
  }
  const uint64_t total = store.counts().samples;
  uint64_t written = 0;
  for (const auto& [task, joints] : tasks)
  {
    std::ofstream out(fs::path(dir) / ("samples_" + task + ".csv"));
    out << "attempt_id,seq,t_s,state_raw,state";
    for (StringView j : splitString(joints, ';'))
      if (!j.empty())
        out << ",effort_" << std::string(j) << "_nm";
    out << "\n";
    Query q(db,
            "SELECT s.attempt_id, s.seq, s.t_s, s.state, s.state - COALESCE(o.offset, 0), s.effort FROM samples s "
            "JOIN attempts a ON a.id = s.attempt_id LEFT JOIN state_offsets o ON o.trial_id = a.trial_id "
            "WHERE a.task = ? ORDER BY s.attempt_id, s.seq");
    q.bind(1, task);
    while (q.next())
    {
      out << q.i(0) << "," << q.i(1) << "," << formatDouble(q.d(2)) << "," << q.number(3) << "," << q.number(4);
      for (double e : q.doubles(5))
        out << "," << formatDouble(e);
      out << "\n";
      if (++written % 200000 == 0)
        std::cerr << "experience: exported " << written << " of " << total << " samples\n";
    }
  }
  std::cerr << "experience: wrote trials.csv, attempts.csv and " << tasks.size() << " samples file(s) to " << dir
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h")
  {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string& cmd = args[0];
  const bool known = cmd == "check" || cmd == "stats" || cmd == "export" || cmd == "migrate";
  if (!known || args.size() < 2 || (cmd == "export" && (args.size() != 4 || args[2] != "--csv")) ||
      (cmd != "export" && args.size() != 2))
  {
    std::cerr << (known ? "experience: wrong arguments for '" + cmd + "'\n"
                        : "experience: unknown command '" + cmd + "'\n")
              << kUsage;
    return 2;
  }
  const std::string& path = args[1];
  if (!fs::exists(path))
  {
    std::cerr << "experience: " << path << " does not exist\n";
    return 2;
  }
  try
  {
    if (cmd == "migrate")
      return migrate(path);
    SqliteExperienceStore::Options options;
    options.read_only = true;
    SqliteExperienceStore store(path, options);
    if (cmd == "check")
      return check(store);
    if (cmd == "stats")
      return stats(store);
    return exportCsv(store, args[3]);
  }
  catch (const std::exception& e)
  {
    std::cerr << "experience: " << e.what() << "\n";
    return 2;
  }
}
