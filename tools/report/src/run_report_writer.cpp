#include "adaptive_bt/report/run_report_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "adaptive_bt/report/report_documents.h"

extern char** environ;

namespace adaptive_bt::report
{
namespace fs = std::filesystem;

namespace
{
void writeFile(const fs::path& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out)
    throw ReportError("cannot write " + path.string());
}

std::string tailOf(const std::string& path, size_t max_chars)
{
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
    s.pop_back();
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}
}  // namespace

RunReportWriter::RunReportWriter(std::string plot_tool, std::string python, double plot_timeout_s)
    : plot_tool_(std::move(plot_tool)), python_(std::move(python)), plot_timeout_s_(plot_timeout_s)
{
}

std::string RunReportWriter::defaultPlotTool()
{
  return ABT_PLOT_TIMELINE_TOOL;
}

void RunReportWriter::write(const RunReportRequest& request) const
{
  std::vector<TrialRecord> trials;
  for (int64_t id : request.trial_ids)
    trials.push_back(readTrialRecord(request.db_path, id));
  std::error_code ec;
  fs::create_directories(request.out_dir, ec);
  if (ec)
    throw ReportError("cannot create the report directory " + request.out_dir + ": " + ec.message());
  const fs::path dir(request.out_dir);
  writeFile(dir / "attempts.md", attemptTableMarkdown(request.title, trials));
  writeFile(dir / "timeline.json", timelineJson(request.title, trials));
  plot((dir / "timeline.json").string(), (dir / "timeline.png").string(), (dir / "plot.log").string());
}

void RunReportWriter::plot(const std::string& json_path, const std::string& png_path, const std::string& log_path) const
{
  // The child has only stdin (/dev/null), stdout and stderr (the log): a host's other
  // descriptors (a nodelet manager's sockets, its files) are not inherited, so the plot does
  // not keep them open. It runs in a process group of its own, so a Ctrl-C to the host's group
  // (roslaunch's terminal) does not cut a plot short: the host waits for it (bounded below).
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
  // The signals the host blocks or ignores are back to their defaults in the child, so that a
  // signal to its group acts on it as on any process.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setpgroup(&attributes, 0);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &all);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<std::string> args = { python_, plot_tool_, json_path, png_path };
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python_.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (rc != 0)
    throw ReportError("cannot start " + python_ + " " + plot_tool_ + ": " + std::strerror(rc));
  // Bounded: a plot that hangs must not keep a host's report worker forever.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(plot_timeout_s_);
  int status = 0;
  while (true)
  {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid)
      break;
    if (done < 0)
      throw ReportError("waiting for " + plot_tool_ + ": " + std::strerror(errno));
    if (std::chrono::steady_clock::now() > deadline)
    {
      kill(-pid, SIGKILL);  // its group: the tool and anything it started
      waitpid(pid, &status, 0);
      throw ReportError(plot_tool_ + " did not finish within " + std::to_string(int(plot_timeout_s_)) +
                        " s and was killed; its log: " + log_path);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw ReportError(plot_tool_ + " failed (" +
                      (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                         : "signal " + std::to_string(WTERMSIG(status))) +
                      "): " + tailOf(log_path, 600));
}

}  // namespace adaptive_bt::report
