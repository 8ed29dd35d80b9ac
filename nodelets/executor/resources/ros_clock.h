#pragma once

#include "adaptive_bt/core/clock.h"

namespace adaptive_bt::nodelets
{
/// The tree's clock under ROS: ros::Time::now(), the simulated time of /clock when
/// /use_sim_time is set, so trees, joint-state stamps and conditions share one time base. It
/// stands still when /clock does (a frozen simulator), as SimClock does in lockstep.
class RosClock : public Clock
{
public:
  Duration now() const override;
};

}  // namespace adaptive_bt::nodelets
