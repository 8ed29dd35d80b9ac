#include "adaptive_bt/lockstep/reporting_motion_planner.h"

#include <cstdio>

namespace adaptive_bt::lockstep
{
namespace
{
const char* kindName(MotionPlanRequest::Kind kind)
{
  switch (kind)
  {
    case MotionPlanRequest::Kind::TO_JOINTS:
      return "to joints";
    case MotionPlanRequest::Kind::TO_TOOL_POSE:
      return "to a tool pose";
    case MotionPlanRequest::Kind::CARTESIAN:
      return "Cartesian";
  }
  return "?";
}
}  // namespace

ReportingMotionPlanner::ReportingMotionPlanner(std::shared_ptr<MotionPlanner> inner,
                                               std::function<void(const std::string&)> report)
    : inner_(std::move(inner)), report_(std::move(report))
{
}

std::string ReportingMotionPlanner::request(const MotionPlanRequest& request)
{
  const std::string why = inner_->request(request);
  kind_ = request.kind;
  speed_factor_ = request.speed_factor;
  reported_ = !why.empty();
  return why;
}

MotionPlanner::State ReportingMotionPlanner::state() const
{
  reportOnce();
  return inner_->state();
}

const MotionPlan& ReportingMotionPlanner::result() const
{
  reportOnce();
  return inner_->result();
}

void ReportingMotionPlanner::reportOnce() const
{
  if (reported_ || !report_)
    return;
  const State s = inner_->state();
  if (s == State::PLANNING || s == State::IDLE)
    return;
  reported_ = true;
  const MotionPlan& p = inner_->result();
  char line[256];
  if (s == State::SUCCEEDED)
    std::snprintf(line, sizeof line,
                  "plan %s: %zu waypoints, %.3f rad, %.2f s to move at speed factor %.2f (planning %.3f s, %d "
                  "iterations)",
                  kindName(kind_), p.positions.size(), p.path_length_rad, p.duration_s, speed_factor_,
                  p.planning_time_s, p.iterations);
  else
    std::snprintf(line, sizeof line, "plan %s %s: %s", kindName(kind_), toStr(s), p.message.c_str());
  report_(line);
}

}  // namespace adaptive_bt::lockstep
