#pragma once

// For the rostests of nodelet starts that must fail with one message naming what is wrong (the
// executor's and the hardware nodelet's bad parameters): nodelets loaded into the test's
// manager (/manager) with the private parameters a case sets, and the fatal messages on /rosout.
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "hardware_test_helpers.h"

namespace abt_test
{
/// Loads the nodelet `type` as `name` into /manager, with the private parameters `set` writes;
/// true when the manager loaded it (its start may still have failed: see FatalMessages).
inline bool loadNodelet(const std::string& name, const std::string& type,
                        const std::function<void(ros::NodeHandle&)>& set)
{
  ros::NodeHandle private_ns(name);
  set(private_ns);
  nodelet::NodeletLoad load;
  load.request.name = name;
  load.request.type = type;
  return ros::service::call("/manager/load_nodelet", load) && load.response.success;
}

/// A start that must fail: the nodelet's name, the private parameters, the message expected.
struct BadStart
{
  std::string name;
  std::function<void(ros::NodeHandle&)> set;
  std::string expected;
};

/// Waits for /manager, then a second more: the manager's log publisher must be connected to
/// /rosout before the first bad start logs, or its message is lost.
inline void waitForManagerLog()
{
  waitFor([] { return ros::service::exists("/manager/load_nodelet", false); }, 30.0);
  ros::WallDuration(1.0).sleep();
}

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
