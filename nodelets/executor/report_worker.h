#pragma once

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "adaptive_bt/report/run_report_writer.h"

namespace adaptive_bt::nodelets
{
/// Writes the executor's goal reports on a thread of its own, so the tick thread never waits
/// for the store to be read or for the plot (tools/report: RunReportWriter, which draws in a
/// posix_spawn'ed child, safe in a multithreaded manager). Each report is written into
/// `<out_dir>.writing` and renamed to `out_dir` when complete, so a reader that sees the folder
/// sees all of it; an incomplete one (the plot failed or was interrupted) is renamed to
/// `<out_dir>.incomplete`. The outcome is logged ("report: DIR", or why it failed); a failure never
/// touches the goal, which has ended already.
class ReportWorker
{
public:
  /// `name`: the executor's, for the log; `writer` writes each report (a test names its plot
  /// tool there).
  explicit ReportWorker(std::string name, report::RunReportWriter writer = report::RunReportWriter());
  /// Finishes the report being written; the queued ones are dropped (and logged).
  ~ReportWorker();
  ReportWorker(const ReportWorker&) = delete;
  ReportWorker& operator=(const ReportWorker&) = delete;

  /// Queues a report; returns at once. Thread-safe.
  void enqueue(report::RunReportRequest request);

private:
  void run();
  void writeOne(const report::RunReportRequest& request) const;

  std::string name_;
  report::RunReportWriter writer_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<report::RunReportRequest> queue_;
  bool stopping_ = false;
  std::thread thread_;  // last: started once everything above exists
};

}  // namespace adaptive_bt::nodelets
