#pragma once
// Private to the strategies library.

#include <cmath>

namespace adaptive_bt::strategies
{
/// Whether the gripper has stopped moving: its position unchanged for a few ticks in a row.
/// Call settled() once per tick while waiting; reset() when a new command is given.
class GripperSettle
{
public:
  void reset() { still_ticks_ = 0; }
  bool settled(double position)
  {
    still_ticks_ = std::fabs(position - last_position_) < 1e-9 ? still_ticks_ + 1 : 0;
    last_position_ = position;
    return still_ticks_ >= kStillTicks;
  }

private:
  static constexpr int kStillTicks = 5;
  int still_ticks_ = 0;
  double last_position_ = 0.0;
};

}  // namespace adaptive_bt::strategies
