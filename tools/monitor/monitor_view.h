#pragma once

#include <string>
#include <vector>

#include "monitor_state.h"

namespace adaptive_bt::monitor
{
/// The text of bt_monitor's screen for `state`, ROS-free so it is tested on its own: at most
/// `height` lines (0: no limit, the whole state), none wider than `width` columns (longer ones
/// are cut, ending in "…"); plain text, no escape sequences (the caller adds colour and
/// cursor movement). Sections: the goal, per task its attempt, strategy, explanation and
/// headroom bars, the tree's node states indented by path, the latest attempts.
std::vector<std::string> renderMonitor(const MonitorState& state, int width, int height);

/// A bar of `width` cells for |effort| against `limit`: '#' filled in proportion up to the
/// limit, '.' the rest; over the limit every cell is '!'. An unknown effort is all '?'.
std::string headroomBar(double effort_nm, double limit_nm, int width);

/// `text` cut to `width` display columns (UTF-8 aware), ending in "…" when it was cut.
std::string fitToWidth(const std::string& text, int width);

}  // namespace adaptive_bt::monitor
