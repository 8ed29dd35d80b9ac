// The executor watches the hardware's fault latch (/hardware/fault): a backend that fails while
// a goal runs aborts the goal at once (no recovery can move: the hardware refuses goals), new
// goals are refused naming the fault, and once ~reset has cleared it goals run again.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include "executor_test_helpers.h"

namespace
{
using abt_test::waitFor;
}

TEST(ExecutorFault, AHardwareFaultAbortsTheGoalAndRefusesNewOnesUntilReset)
{
  abt_test::ExecutorWatch watch;
  ASSERT_EQ(watch.waitReady(60.0), "");
  const std::string away = abt_test::armPositions(watch.joints.last(), 0.5);

  abt_test::RunTaskGoal goal(watch.client);
  goal.send("", { "target=" + away, "duration_s=5.0" });
  ASSERT_TRUE(waitFor([&] { return goal.state() == actionlib::SimpleClientGoalState::ACTIVE; }, 20.0));
  ros::WallDuration(0.5).sleep();
  ASSERT_TRUE(abt_test::scriptHardware({ "write" })) << "cannot script the hardware";

  ASSERT_TRUE(goal.waitDone(10.0)) << "the goal did not end when the hardware failed";
  EXPECT_EQ(goal.state(), actionlib::SimpleClientGoalState::ABORTED);
  ASSERT_TRUE(goal.result());
  EXPECT_NE(goal.result()->exit_reason.find("hardware fault: write() threw"), std::string::npos)
      << goal.result()->exit_reason;

  abt_test::RunTaskGoal refused(watch.client);
  refused.send("", { "target=" + away, "duration_s=1.0" });
  ASSERT_TRUE(refused.waitDone(10.0));
  EXPECT_EQ(refused.state(), actionlib::SimpleClientGoalState::REJECTED);
  EXPECT_NE(refused.state().getText().find("the hardware has a fault latched (/hardware/fault)"), std::string::npos)
      << refused.state().getText();

  ASSERT_TRUE(abt_test::scriptHardware({}));
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("/hardware/reset", reset));
  ASSERT_TRUE(reset.response.success) << reset.response.message;
  abt_test::RunTaskGoal after(watch.client);
  ASSERT_TRUE(waitFor(
      [&]
      {
        after.send("", { "target=" + away, "duration_s=1.0" });
        after.waitDone(10.0);
        return after.state() != actionlib::SimpleClientGoalState::REJECTED;
      },
      10.0))
      << "still refused after the reset: " << after.state().getText();
  EXPECT_EQ(after.state(), actionlib::SimpleClientGoalState::SUCCEEDED) << after.state().getText();
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "executor_fault_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
