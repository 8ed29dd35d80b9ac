// The executor's report worker runs the plot in a child that has only stdin, stdout and
// stderr of the host's file descriptors, and a process group of its own: in a nodelet manager
// it must not hold the manager's sockets open, nor take a Ctrl-C sent to the manager's group.
// The plot tool here is a stand-in that records what the child has; no master is needed.

#include "report_worker.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../common/temp_dir.h"

namespace fs = std::filesystem;
using adaptive_bt::nodelets::ReportWorker;
using adaptive_bt::report::RunReportRequest;
using adaptive_bt::report::RunReportWriter;

namespace
{
/// A plot tool that writes, beside the png it is asked for, `child.txt`: its pid and process
/// group, then one line "FD -> TARGET" per open descriptor (the directory being listed is left
/// out: it is closed again by the time it is looked at).
const char* const kRecordingPlotTool = R"(import os, sys
out = os.path.join(os.path.dirname(sys.argv[2]), 'child.txt')
lines = ['pid %d pgid %d' % (os.getpid(), os.getpgid(0))]
for fd in sorted(os.listdir('/proc/self/fd'), key=int):
    try:
        lines.append('%s -> %s' % (fd, os.readlink('/proc/self/fd/' + fd)))
    except OSError:
        pass
with open(out, 'w') as f:
    f.write('\n'.join(lines) + '\n')
)";

std::string readAll(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}
}  // namespace

TEST(ReportWorker, ThePlotChildHasOnlyTheStandardStreamsAndAGroupOfItsOwn)
{
  abt_test::TempDir dir("report_worker_test");
  std::ofstream(dir.file("recording_plot.py")) << kRecordingPlotTool;
  // What a manager holds open without close-on-exec: a socket (roscpp's connections) and a file.
  const int socket_fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(socket_fd, 0);
  std::FILE* held_file = std::fopen(dir.file("held.txt").c_str(), "w");
  ASSERT_NE(held_file, nullptr);

  RunReportRequest request;  // no trials: an empty table and timeline, then the plot
  request.db_path = dir.file("unused.db");
  request.out_dir = dir.file("report");
  request.title = "fd test";
  {
    ReportWorker worker("report_worker_test", RunReportWriter(dir.file("recording_plot.py")));
    worker.enqueue(request);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(request.out_dir) && !fs::exists(request.out_dir + ".incomplete") &&
           std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::close(socket_fd);
  std::fclose(held_file);
  ASSERT_TRUE(fs::exists(request.out_dir))
      << "the report was not completed; plot.log: " << readAll(request.out_dir + ".incomplete/plot.log");

  std::istringstream child(readAll(request.out_dir + "/child.txt"));
  std::string header;
  std::getline(child, header);
  int pid = 0, pgid = 0;
  ASSERT_EQ(std::sscanf(header.c_str(), "pid %d pgid %d", &pid, &pgid), 2) << header;
  EXPECT_EQ(pgid, pid) << "the plot child is not the leader of a process group of its own";
  EXPECT_NE(pgid, ::getpgrp()) << "the plot child is in the host's process group";

  std::vector<std::string> descriptors;
  for (std::string line; std::getline(child, line);)
    descriptors.push_back(line);
  ASSERT_EQ(descriptors.size(), 3u) << "the plot child holds more than stdin, stdout and stderr:\n"
                                    << ::testing::PrintToString(descriptors);
  EXPECT_EQ(descriptors[0], "0 -> /dev/null");
  EXPECT_THAT(descriptors[1], ::testing::StartsWith("1 -> ")) << "stdout";
  EXPECT_THAT(descriptors[1], ::testing::EndsWith("/plot.log"));
  EXPECT_THAT(descriptors[2], ::testing::StartsWith("2 -> ")) << "stderr";
  EXPECT_THAT(descriptors[2], ::testing::EndsWith("/plot.log"));
}
