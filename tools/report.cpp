// report: the report of one recorded trial, from the experience store (lockstep or ROS).
//
//   report DB --trial N --out DIR
//
// Writes DIR/attempts.md (the attempt table), DIR/timeline.json (its export) and
// DIR/timeline.png (tools/plot_timeline.py, Debian's matplotlib); prints "report: DIR".
// Exit status: 0 written, 1 the report could not be written (the plot failed, the directory),
// 2 bad arguments, a store that is missing or not an experience store, an unknown trial.

#include <iostream>
#include <string>
#include <vector>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/report/run_report_writer.h"

using namespace adaptive_bt;

namespace
{
const char* const kUsage =
    "usage: report DB --trial N --out DIR\n"
    "Writes the report of trial N of the experience store DB into DIR: attempts.md (the attempt\n"
    "table), timeline.json and timeline.png (the limiting joint's effort per attempt against its\n"
    "active limit). `experience stats DB` and `experience export DB --csv D` list the trials.\n";
}

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h"))
  {
    std::cout << kUsage;
    return 0;
  }
  std::string db, out, trial_text;
  for (size_t i = 0; i < args.size(); ++i)
  {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--trial" && has_value)
      trial_text = args[++i];
    else if (args[i] == "--out" && has_value)
      out = args[++i];
    else if (db.empty() && args[i].rfind("--", 0) != 0)
      db = args[i];
    else
    {
      std::cerr << "report: unexpected argument '" << args[i] << "'" << (has_value ? "" : " (or its value is missing)")
                << "\n"
                << kUsage;
      return 2;
    }
  }
  if (db.empty() || out.empty() || trial_text.empty())
  {
    std::cerr << "report: "
              << (db.empty()    ? "the experience store DB"
                  : out.empty() ? "--out DIR"
                                : "--trial N")
              << " is missing\n"
              << kUsage;
    return 2;
  }
  int64_t trial = 0;
  try
  {
    trial = convertFromString<int64_t>(trial_text);
  }
  catch (const std::exception&)
  {
    std::cerr << "report: --trial '" << trial_text << "': expected a trial id (an integer, e.g. 1)\n";
    return 2;
  }
  report::RunReportRequest request;
  request.db_path = db;
  request.trial_ids = { trial };
  request.out_dir = out;
  request.title = "Trial " + std::to_string(trial) + " of " + db;
  report::TrialRecord record;
  try
  {
    record = report::readTrialRecord(db, trial);  // the bad inputs first, with exit status 2
  }
  catch (const std::exception& ex)
  {
    std::cerr << "report: " << ex.what() << "\n";
    return 2;
  }
  request.title = "Task " + record.task + ", trial " + std::to_string(trial) + " (run " + record.run + ")";
  try
  {
    report::RunReportWriter().write(request);
  }
  catch (const std::exception& ex)
  {
    std::cerr << "report: " << ex.what() << "\n";
    return 1;
  }
  std::cout << "report: " << out << "\n";
  return 0;
}
