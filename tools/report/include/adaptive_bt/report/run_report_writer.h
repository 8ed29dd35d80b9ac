#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "adaptive_bt/report/trial_record.h"

namespace adaptive_bt::report
{
/// What a report is made of: the trials of one run (one RunTask goal, or one recorded trial).
struct RunReportRequest
{
  std::string db_path;             ///< the experience store (a file: it is read on its own connection)
  std::vector<int64_t> trial_ids;  ///< in the order the tasks started
  std::string out_dir;             ///< created when missing
  std::string title;               ///< the heading of attempts.md and of the plot
};

/// Writes a run's report from the experience store: `attempts.md`, `timeline.json` (the
/// export the plot reads) and `timeline.png`, drawn by tools/plot_timeline.py with Debian's
/// matplotlib in a child process (posix_spawn: safe from a multithreaded process such as a
/// nodelet manager; its stdout and stderr go to `plot.log`). The child has no other file
/// descriptor of the host's (stdin is /dev/null) and a process group of its own, so it neither
/// holds the host's sockets open nor takes a Ctrl-C meant for the host's group. Blocking: it reads the store and waits
/// for the plot (at most `plot_timeout_s`), so a ROS host calls it off its tick thread.
class RunReportWriter
{
public:
  /// `plot_tool`: the path of plot_timeline.py; `python` the interpreter that has matplotlib.
  explicit RunReportWriter(std::string plot_tool = defaultPlotTool(), std::string python = "/usr/bin/python3",
                           double plot_timeout_s = 60.0);

  /// Throws ReportError naming what failed (the store, the trial, the directory, the plot
  /// with the end of its log). Files written before a failure stay.
  void write(const RunReportRequest& request) const;

  /// tools/plot_timeline.py of this source tree.
  static std::string defaultPlotTool();

private:
  void plot(const std::string& json_path, const std::string& png_path, const std::string& log_path) const;

  std::string plot_tool_;
  std::string python_;
  double plot_timeout_s_;
};

}  // namespace adaptive_bt::report
