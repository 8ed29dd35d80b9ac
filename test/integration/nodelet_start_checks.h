#pragma once

// For the rostests of nodelet starts that must fail with one message naming what is wrong (the
// executor's and the hardware nodelet's bad parameters): nodelets loaded into the test's
// manager (/manager) with the private parameters a case sets, and the fatal messages on /rosout.
#include <gtest/gtest.h>
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <functional>
#include <memory>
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

/// Loads each of `cases` as the nodelet `type` and expects one fatal message from its start:
/// "WHO 'NAME': cannot start: " followed by its `expected` text (all the rest with `whole`,
/// else somewhere in it).
inline void expectStartsFail(const FatalMessages& fatal, const std::string& type, const std::string& who,
                             const std::vector<BadStart>& cases, bool whole)
{
  for (const BadStart& c : cases)
  {
    ASSERT_TRUE(loadNodelet(c.name, type, c.set)) << c.name << ": the manager did not load the nodelet";
    const std::string prefix = who + " '" + c.name + "': cannot start: ";
    const std::string message = fatal.find(prefix, 20.0);
    if (message.empty())
    {
      ADD_FAILURE() << c.name << ": no fatal message starting \"" << prefix << "\"";
      continue;
    }
    if (whole)
      EXPECT_EQ(message, prefix + c.expected) << c.name;
    else
      EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << " said: " << message;
    EXPECT_EQ(fatal.count(prefix), 1) << c.name << ": one message per start";
  }
}

/// The main() of such a rostest: ROS under `node_name` with two spinner threads, `fatal`
/// listening (and the manager's log connected) before the first test, then the tests.
inline int runStartTests(int argc, char** argv, const std::string& node_name, std::unique_ptr<FatalMessages>& fatal)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, node_name);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::NodeHandle nh;
  fatal = std::make_unique<FatalMessages>(nh);
  waitForManagerLog();
  const int status = RUN_ALL_TESTS();
  fatal.reset();
  return status;
}

}  // namespace abt_test
