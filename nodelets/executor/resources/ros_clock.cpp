#include "ros_clock.h"

#include <ros/time.h>

namespace adaptive_bt::nodelets
{
Clock::Duration RosClock::now() const
{
  return Duration(ros::Time::now().toNSec());
}

}  // namespace adaptive_bt::nodelets
