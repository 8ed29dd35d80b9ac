// bt_monitor's screen as a function of its state (tools/monitor): the golden text of a sample
// state, the headroom bars' widths, cutting to a narrow terminal and to a short one.

#include "monitor/monitor_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace adaptive_bt::monitor;
using ::testing::ElementsAre;

namespace
{
MonitorState sampleState()
{
  MonitorState s;
  s.executor = "/executor";
  s.tree = "Tighten";
  s.goal_id = "goal-1";
  s.has_status = true;
  s.has_tree_state = true;
  // Paths as TreeNode::fullPath() gives them: the root's is "<tree ID>/<name>".
  s.nodes = { { "Tighten/tighten", "RUNNING" },
              { "Tighten/tighten/monitor", "RUNNING" },
              { "Tighten/tighten/monitor/fast", "RUNNING" } };
  MonitorTask t;
  t.task = "tighten";
  t.running = true;
  t.attempt = 3;
  t.counted_attempts = 0;
  t.strategy = "fast";
  t.explanation = "lowest time";
  t.ended_outcome = "condition_fired";
  t.ended_by = "effort_limit";
  t.headroom = { { "joint6", -1.15, 2.3 }, { "joint5", 3.0, 2.0 } };
  s.tasks = { t };
  s.attempts = { { "tighten", 1, "fast", "strategy_finished", "", 1.0, "no" },
                 { "tighten", 2, "fast", "condition_fired", "effort_limit", 0.5, "no" } };
  return s;
}
}  // namespace

TEST(MonitorView, GoldenTextOfASampleState)
{
  // Width 72: the bars are 28 cells wide (width - 44).
  EXPECT_THAT(renderMonitor(sampleState(), 72, 0),
              ElementsAre("bt_monitor /executor  tree Tighten  goal goal-1",
                          "task tighten  attempt 3 (0 counted)  strategy fast  [running]", "  why: lowest time",
                          "  last attempt ended: condition_fired by effort_limit",
                          "    joint6   [##############..............] 1.15 / 2.30 N·m  50 %",
                          "    joint5   [!!!!!!!!!!!!!!!!!!!!!!!!!!!!] 3.00 / 2.00 N·m  150 %",
                          "tree:", "  tighten  RUNNING", "    monitor  RUNNING", "      fast  RUNNING",
                          "attempts:", "  tighten #1  fast  strategy_finished  1.00 s  counted no",
                          "  tighten #2  fast  condition_fired by effort_limit  0.50 s  counted no"));
}

TEST(MonitorView, BarWidthsFollowTheRatio)
{
  EXPECT_EQ(headroomBar(0.0, 2.0, 10), "..........");
  EXPECT_EQ(headroomBar(1.0, 2.0, 10), "#####.....");
  EXPECT_EQ(headroomBar(-1.5, 2.0, 8), "######..");  // |effort|
  EXPECT_EQ(headroomBar(2.0, 2.0, 10), "##########");
  EXPECT_EQ(headroomBar(2.01, 2.0, 4), "!!!!");
  EXPECT_EQ(headroomBar(std::numeric_limits<double>::quiet_NaN(), 2.0, 3), "???");
  EXPECT_EQ(headroomBar(1.0, 0.0, 3), "???");
  EXPECT_EQ(headroomBar(1.0, 2.0, 0), "");
  // The bar's width follows the terminal: 8 cells at least, 40 at most.
  const auto narrow = renderMonitor(sampleState(), 30, 0);
  EXPECT_EQ(narrow[4], "    joint6   [####....] 1.15 …");
  const auto wide = renderMonitor(sampleState(), 200, 0);
  EXPECT_EQ(wide[4], "    joint6   [" + std::string(20, '#') + std::string(20, '.') + "] 1.15 / 2.30 N·m  50 %");
}

TEST(MonitorView, CutToANarrowTerminal)
{
  for (const std::string& line : renderMonitor(sampleState(), 20, 0))
    EXPECT_LE(line.size(), 20u + 3u) << line;  // 19 columns and "…" (3 bytes in UTF-8)
  EXPECT_EQ(renderMonitor(sampleState(), 20, 0)[0], "bt_monitor /executo…");
  // Multi-byte characters count as one column each and are never cut in half.
  EXPECT_EQ(fitToWidth("ab·cd", 4), "ab·…");
  EXPECT_EQ(fitToWidth("ab·cd", 5), "ab·cd");
  EXPECT_EQ(fitToWidth("abc", 0), "");
}

TEST(MonitorView, CutToAShortTerminal)
{
  // 11 rows: the 6 of the goal and the task, then of the 5 left the log's heading and its
  // newest entry, and the tree's heading, its root and how many nodes are not shown.
  EXPECT_THAT(renderMonitor(sampleState(), 80, 11),
              ElementsAre("bt_monitor /executor  tree Tighten  goal goal-1",
                          "task tighten  attempt 3 (0 counted)  strategy fast  [running]", "  why: lowest time",
                          "  last attempt ended: condition_fired by effort_limit",
                          "    joint6   [" + std::string(18, '#') + std::string(18, '.') + "] 1.15 / 2.30 N·m  50 %",
                          "    joint5   [" + std::string(36, '!') + "] 3.00 / 2.00 N·m  150 %",
                          "tree:", "  tighten  RUNNING", "  … 2 more node(s)",
                          "attempts:", "  tighten #2  fast  condition_fired by effort_limit  0.50 s  counted no"));
  // 9 rows: 3 left, all the tree's (its heading, root, and the count of the rest).
  const auto nine = renderMonitor(sampleState(), 80, 9);
  ASSERT_EQ(nine.size(), 9u);
  EXPECT_EQ(nine[8], "  … 2 more node(s)");
  EXPECT_EQ(renderMonitor(sampleState(), 80, 3).size(), 3u);
}

TEST(MonitorView, BeforeAnythingArrived)
{
  MonitorState s;
  s.executor = "/e";
  EXPECT_THAT(renderMonitor(s, 80, 0),
              ElementsAre("bt_monitor /e  tree —  goal (none running)", "waiting for /e/status and /e/tree_state ...",
                          "tree:", "  (no tree state yet)", "attempts:", "  (none ended since bt_monitor started)"));
  // After a goal: an empty tree state came.
  s.has_tree_state = true;
  EXPECT_EQ(renderMonitor(s, 80, 0)[2], "  (no goal running)");
}
