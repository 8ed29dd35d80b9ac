#include "monitor_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/fixed_decimals.h"

namespace adaptive_bt::monitor
{
namespace
{
using tools::fixedDecimals;

bool isContinuationByte(unsigned char c)
{
  return (c & 0xC0) == 0x80;
}

size_t displayColumns(const std::string& text)
{
  size_t n = 0;
  for (unsigned char c : text)
    n += isContinuationByte(c) ? 0 : 1;
  return n;
}

std::string headroomLine(const MonitorHeadroom& h, int width)
{
  const int bar_width = std::clamp(width - 44, 8, 40);
  std::string name = h.joint;
  name.resize(std::max<size_t>(name.size(), 8), ' ');
  const bool known = std::isfinite(h.effort_nm);
  const std::string numbers =
      (known ? fixedDecimals(std::fabs(h.effort_nm), 2) : std::string("?")) + " / " + fixedDecimals(h.limit_nm, 2) +
      " N·m" +
      (known && h.limit_nm > 0.0 ? "  " + fixedDecimals(100.0 * std::fabs(h.effort_nm) / h.limit_nm, 0) + " %" : "");
  return "    " + name + " [" + headroomBar(h.effort_nm, h.limit_nm, bar_width) + "] " + numbers;
}

std::vector<std::string> taskLines(const MonitorTask& t, int width)
{
  std::vector<std::string> out;
  out.push_back("task " + t.task + "  attempt " + std::to_string(t.attempt) + " (" +
                std::to_string(t.counted_attempts) + " counted)  strategy " +
                (t.strategy.empty() ? std::string("—") : t.strategy) + (t.running ? "  [running]" : "  [ended]"));
  if (!t.explanation.empty())
    out.push_back("  why: " + t.explanation);
  if (!t.ended_outcome.empty())
    out.push_back("  last attempt ended: " + t.ended_outcome + (t.ended_by.empty() ? "" : " by " + t.ended_by));
  if (t.headroom.empty())
    out.push_back("  headroom: no limited joint (no strategy runs)");
  for (const MonitorHeadroom& h : t.headroom)
    out.push_back(headroomLine(h, width));
  return out;
}

size_t depthOf(const MonitorNode& n)
{
  return size_t(std::count(n.path.begin(), n.path.end(), '/'));
}

/// The node's own name, indented by its depth below the shallowest node (the root's path is
/// already "Tree/root").
std::string nodeLine(const MonitorNode& n, size_t root_depth)
{
  const size_t slash = n.path.rfind('/');
  const std::string name = slash == std::string::npos ? n.path : n.path.substr(slash + 1);
  return "  " + std::string(2 * (depthOf(n) - std::min(root_depth, depthOf(n))), ' ') + name + "  " + n.status;
}

std::string attemptLine(const MonitorAttempt& a)
{
  return "  " + a.task + " #" + std::to_string(a.attempt) + "  " + (a.strategy.empty() ? "—" : a.strategy) + "  " +
         a.outcome + (a.ended_by.empty() ? "" : " by " + a.ended_by) + "  " + fixedDecimals(a.duration_s, 2) +
         " s  counted " + a.counted;
}

/// Fits the tree and the attempt log into `rows` lines below the goal and the tasks: the log
/// keeps a third (at least its heading and newest entry, once 4 rows are left), the tree the
/// rest (its first rows: the root and what runs under it, then how many are not shown), and
/// the log takes what the tree does not need.
void appendTreeAndLog(std::vector<std::string>& lines, std::vector<std::string> tree,
                      const std::vector<std::string>& log, size_t rows)
{
  size_t log_rows = rows >= 4 ? std::min(log.size(), std::max<size_t>(2, rows / 3)) : 0;
  const size_t tree_rows = std::min(tree.size(), rows - log_rows);
  log_rows = std::min(log.size(), rows - tree_rows);
  if (tree_rows > 0 && tree_rows < tree.size())
  {
    const size_t hidden = tree.size() - tree_rows + 1;
    tree.resize(tree_rows - 1);
    tree.push_back("  … " + std::to_string(hidden) + " more node(s)");
  }
  else
    tree.resize(tree_rows);
  lines.insert(lines.end(), tree.begin(), tree.end());
  if (log_rows == 0)
    return;
  lines.push_back(log.front());  // the heading, then the newest entries
  lines.insert(lines.end(), log.end() - long(log_rows - 1), log.end());
}
}  // namespace

std::string headroomBar(double effort_nm, double limit_nm, int width)
{
  if (width <= 0)
    return {};
  if (!std::isfinite(effort_nm) || !(limit_nm > 0.0))
    return std::string(size_t(width), '?');
  const double ratio = std::fabs(effort_nm) / limit_nm;
  if (ratio > 1.0)
    return std::string(size_t(width), '!');
  const int filled = int(std::lround(ratio * width));
  return std::string(size_t(filled), '#') + std::string(size_t(width - filled), '.');
}

std::string fitToWidth(const std::string& text, int width)
{
  if (width <= 0)
    return {};
  if (displayColumns(text) <= size_t(width))
    return text;
  // Keep width - 1 columns (whole characters), then the ellipsis.
  std::string out;
  size_t columns = 0;
  for (char c : text)
  {
    if (!isContinuationByte(static_cast<unsigned char>(c)) && ++columns > size_t(width - 1))
      break;
    out += c;
  }
  return out + "…";
}

std::vector<std::string> renderMonitor(const MonitorState& state, int width, int height)
{
  std::vector<std::string> lines, tree, log;
  lines.push_back("bt_monitor " + state.executor + "  tree " + (state.tree.empty() ? "—" : state.tree) + "  goal " +
                  (state.goal_id.empty() ? "(none running)" : state.goal_id));
  if (!state.has_status && !state.has_tree_state)
    lines.push_back("waiting for " + state.executor + "/status and " + state.executor + "/tree_state ...");
  for (const MonitorTask& t : state.tasks)
    for (std::string& line : taskLines(t, width))
      lines.push_back(std::move(line));
  if (!state.last_event.empty())
    lines.push_back("event: " + state.last_event);
  tree.push_back("tree:");
  size_t root_depth = state.nodes.empty() ? 0 : depthOf(state.nodes.front());
  for (const MonitorNode& n : state.nodes)
    root_depth = std::min(root_depth, depthOf(n));
  for (const MonitorNode& n : state.nodes)
    tree.push_back(nodeLine(n, root_depth));
  if (state.nodes.empty())
    tree.push_back(state.has_tree_state ? "  (no goal running)" : "  (no tree state yet)");
  log.push_back("attempts:");
  for (const MonitorAttempt& a : state.attempts)
    log.push_back(attemptLine(a));
  if (state.attempts.empty())
    log.push_back("  (none ended since bt_monitor started)");

  if (height <= 0)
  {
    lines.insert(lines.end(), tree.begin(), tree.end());
    lines.insert(lines.end(), log.begin(), log.end());
  }
  else
  {
    if (lines.size() > size_t(height))
      lines.resize(size_t(height));
    appendTreeAndLog(lines, std::move(tree), log, size_t(height) - lines.size());
  }
  for (std::string& line : lines)
    line = fitToWidth(line, width);
  return lines;
}

}  // namespace adaptive_bt::monitor
