#pragma once

// The fatal messages on /rosout, for the rostests of starts that must fail with one message
// naming what is wrong (the executor's and the hardware nodelet's bad parameters).
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <mutex>
#include <string>
#include <vector>

#include "hardware_test_helpers.h"

namespace abt_test
{
class FatalMessages
{
public:
  /// Keeps the fatal ones only, so the other levels cannot crowd them out.
  explicit FatalMessages(ros::NodeHandle& nh) : sub_(nh.subscribe("/rosout", 1000, &FatalMessages::callback, this)) {}

  /// The first fatal message containing `text`, or "" when none came within `wall_s`.
  std::string find(const std::string& text, double wall_s) const
  {
    std::string found;
    waitFor(
        [&]
        {
          std::lock_guard<std::mutex> lock(mutex_);
          for (const auto& m : fatal_)
            if (m.find(text) != std::string::npos)
            {
              found = m;
              return true;
            }
          return false;
        },
        wall_s);
    return found;
  }

  /// How many fatal messages so far contain `text`.
  int count(const std::string& text) const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    int n = 0;
    for (const auto& m : fatal_)
      n += m.find(text) != std::string::npos;
    return n;
  }

private:
  void callback(const rosgraph_msgs::Log::ConstPtr& m)
  {
    if (m->level != rosgraph_msgs::Log::FATAL)
      return;
    std::lock_guard<std::mutex> lock(mutex_);
    fatal_.push_back(m->msg);
  }

  mutable std::mutex mutex_;
  std::vector<std::string> fatal_;  // under mutex_
  ros::Subscriber sub_;
};

}  // namespace abt_test
