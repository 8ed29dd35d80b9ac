// The hardware nodelet's private parameters: a wrong value, a wrong type or an unknown
// (misspelt) name stops the start with one fatal message that names the parameter, its value
// and what was expected, or the closest known name; the manager stays up, and a nodelet with
// every parameter set correctly starts.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hardware_test_helpers.h"
#include "nodelet_start_checks.h"

namespace
{
using abt_test::waitFor;

std::unique_ptr<abt_test::FatalMessages> g_fatal;

std::string scenePath()
{
  std::string scene;
  ros::NodeHandle("~").getParam("scene", scene);
  return scene;
}

/// Loads adaptive_bt/HardwareNodelet as `name` into the manager, with the private parameters
/// `set` writes.
bool loadHardware(const std::string& name, const std::function<void(ros::NodeHandle&)>& set)
{
  return abt_test::loadNodelet(name, "adaptive_bt/HardwareNodelet", set);
}

const char* const kKnown =
    "(known: hardware, scene, seed, real_time_factor, tf_rate_hz, heartbeat_timeout_s, require_heartbeat, "
    "driver, arm_thread_priority)";
}  // namespace

TEST(HardwareParameters, AWrongOrUnknownParameterFailsTheStartNamingIt)
{
  ASSERT_TRUE(waitFor([] { return ros::service::exists("/manager/load_nodelet", false); }, 30.0));
  const std::string scene = scenePath();
  ASSERT_FALSE(scene.empty());
  // Each nodelet has a scene (SimHardware needs one) and one parameter that is wrong.
  struct WrongParameter
  {
    std::string nodelet;
    std::string parameter;
    XmlRpc::XmlRpcValue value;
    std::string expected;
  };
  const std::vector<WrongParameter> wrong = {
    { "/negative_rtf_hardware", "real_time_factor", -1.0,
      "parameter ~real_time_factor is -1; expected a number above 0 (simulated seconds per wall second)" },
    { "/fast_tf_hardware", "tf_rate_hz", 150.0,
      "parameter ~tf_rate_hz is 150; expected a rate above 0 and at most 100 Hz" },
    { "/zero_heartbeat_hardware", "heartbeat_timeout_s", 0,
      "parameter ~heartbeat_timeout_s is 0; expected a time above 0 s (the arm stops when no heartbeat came for "
      "that long)" },
    // A value of the wrong type was taken for the default before.
    { "/text_rtf_hardware", "real_time_factor", std::string("fast"),
      "parameter ~real_time_factor is the string 'fast'; expected a number above 0 (simulated seconds per wall "
      "second)" },
    { "/text_heartbeat_hardware", "require_heartbeat", std::string("no"),
      "parameter ~require_heartbeat is the string 'no'; expected true or false" },
    { "/priority_hardware", "arm_thread_priority", 120,
      "parameter ~arm_thread_priority is 120; expected 0 (default scheduling) or a SCHED_FIFO priority 1-99" },
    { "/text_driver_hardware", "driver", std::string("fast"),
      "parameter ~driver is the string 'fast'; expected a namespace of the driver's own parameters (~driver/NAME: a "
      "string, number or true/false)" },
    // A misspelt name was ignored before, and the default used.
    { "/misspelt_heartbeat_hardware", "heartbeat_timout_s", 0.3,
      std::string("unknown parameter ~heartbeat_timout_s; the closest known one is ~heartbeat_timeout_s ") + kKnown },
    { "/misspelt_rtf_hardware", "realtime_factor", 2.0,
      std::string("unknown parameter ~realtime_factor; the closest known one is ~real_time_factor ") + kKnown },
  };
  std::vector<abt_test::BadStart> cases;
  for (const WrongParameter& w : wrong)
    cases.push_back({ w.nodelet,
                      [&scene, w](ros::NodeHandle& p)
                      {
                        p.setParam("scene", scene);
                        p.setParam(w.parameter, w.value);
                      },
                      w.expected });
  abt_test::expectStartsFail(*g_fatal, "adaptive_bt/HardwareNodelet", "hardware nodelet", cases, true);
}

// ~driver/NAME reaches the backend: SimHardware reads none, so it refuses the one given, by name.
TEST(HardwareParameters, TheDriversOwnParametersReachTheBackend)
{
  ASSERT_TRUE(waitFor([] { return ros::service::exists("/manager/load_nodelet", false); }, 30.0));
  const std::string scene = scenePath();
  std::vector<abt_test::BadStart> cases = { { "/driver_param_hardware",
                                              [&scene](ros::NodeHandle& p)
                                              {
                                                p.setParam("scene", scene);
                                                p.setParam("driver/gain_nm_per_rad", 12.5);
                                              },
                                              "hardware 'adaptive_bt/SimHardware': " } };
  abt_test::expectStartsFail(*g_fatal, "adaptive_bt/HardwareNodelet", "hardware nodelet", cases, false);
  EXPECT_NE(g_fatal->find("'/driver_param_hardware'", 1.0).find("gain_nm_per_rad"), std::string::npos)
      << g_fatal->find("'/driver_param_hardware'", 1.0);
}

TEST(HardwareParameters, EveryKnownParameterSetStarts)
{
  ASSERT_TRUE(waitFor([] { return ros::service::exists("/manager/load_nodelet", false); }, 30.0));
  const std::string scene = scenePath();
  ros::NodeHandle nh;
  abt_test::LatestMessage<sensor_msgs::JointState> joints(nh, "/joint_states");
  ASSERT_TRUE(loadHardware("/good_hardware",
                           [&](ros::NodeHandle& p)
                           {
                             p.setParam("hardware", std::string("adaptive_bt/SimHardware"));
                             p.setParam("scene", scene);
                             p.setParam("seed", 7);
                             p.setParam("real_time_factor", 2);  // an integer is a number too
                             p.setParam("tf_rate_hz", 50.0);
                             p.setParam("heartbeat_timeout_s", 0.5);
                             p.setParam("require_heartbeat", false);
                             p.setParam("arm_thread_priority", 0);
                           }));
  EXPECT_TRUE(waitFor([&] { return joints.count() > 10; }, 20.0))
      << "no joint states from /good_hardware; it said: " << g_fatal->find("'/good_hardware'", 0.1);
  EXPECT_EQ(g_fatal->count("/good_hardware"), 0);
}

int main(int argc, char** argv)
{
  return abt_test::runStartTests(argc, argv, "hardware_parameters_rostest", g_fatal);
}
