// The groceries task's gripper conditions on a scripted gripper reading: what each fires on,
// what it does not, and that it fails closed (a sensor fault) on a reading it cannot use.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "adaptive_bt/conditions/gripper_firm_condition.h"
#include "adaptive_bt/conditions/gripper_spike_condition.h"
#include "adaptive_bt/conditions/object_slip_condition.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
ParameterMap params(std::map<std::string, std::string> values)
{
  return ParameterMap(std::move(values));
}

struct Gripper : public JointStateSource
{
  JointStateReading r;
  Gripper()
  {
    r.names = { "joint2", "jointGripper" };
    r.position_rad = { 1.0, -1.2 };
    r.effort_nm = { 5.0, 0.0 };
    r.stamp_s = 0.0;
  }
  const JointStateReading& latest() const override { return r; }
  void publish(double t_s, double position_rad, double effort_nm)
  {
    r.stamp_s = t_s;
    r.position_rad[1] = position_rad;
    r.effort_nm[1] = effort_nm;
  }
};

struct Fixture
{
  std::shared_ptr<Gripper> gripper = std::make_shared<Gripper>();
  ResourceRegistry resources;
  std::shared_ptr<Strategy> fragile = std::make_shared<strategies::SubtreeStrategy>();
  std::shared_ptr<Strategy> robust = std::make_shared<strategies::SubtreeStrategy>();
  std::string task = "grasp";
  Fixture()
  {
    resources.add<JointStateSource>(gripper);
    // The grasp of an item whose grip limit is 60 N (3.3 N·m through the 0.055 m lever).
    fragile->initialize(
        "grasp_item", "adaptive_bt/SubtreeStrategy",
        params({ { "tree", "T" }, { "joints", "joint2;jointGripper" }, { "effort_limits_nm", "30;3.3" } }), resources);
    robust->initialize("carry", "adaptive_bt/SubtreeStrategy",
                       params({ { "tree", "T" }, { "joints", "joint2" }, { "effort_limits_nm", "30" } }), resources);
  }
  ConditionContext context(double now_s, const Strategy& s) const
  {
    ConditionContext c;
    c.task = &task;
    c.active_strategy = &s;
    c.now_s = now_s;
    return c;
  }
};
}  // namespace

TEST(GripperSpikeCondition, FiresNearAFragileItemsGripLimitAfterItsDebounce)
{
  Fixture f;
  conditions::GripperSpikeCondition spike;
  spike.initialize("grip_spike", "adaptive_bt/GripperSpikeCondition", params({}), f.resources);
  f.gripper->publish(0.002, -1.2, 2.9);  // below 90 % of 3.3 = 2.97
  EXPECT_TRUE(spike.check(f.context(0.002, *f.fragile)).satisfied);
  f.gripper->publish(0.004, -1.2, 3.1);
  EXPECT_TRUE(spike.check(f.context(0.004, *f.fragile)).satisfied);  // one reading: debounced
  EXPECT_TRUE(spike.check(f.context(0.004, *f.fragile)).satisfied);  // the same reading again
  f.gripper->publish(0.006, -1.2, 3.1);
  const ConditionResult fired = spike.check(f.context(0.006, *f.fragile));
  EXPECT_FALSE(fired.satisfied);
  EXPECT_FALSE(fired.sensor_fault);
  EXPECT_THAT(fired.reason,
              HasSubstr("gripper effort spike on a fragile item: jointGripper effort 3.1 N·m > 2.97 N·m"));
  // A strategy that holds nothing fragile (no gripper limit) is not judged.
  EXPECT_TRUE(spike.check(f.context(0.006, *f.robust)).satisfied);
}

TEST(GripperSpikeCondition, FailsClosedOnAReadingItCannotUse)
{
  Fixture f;
  conditions::GripperSpikeCondition spike;
  spike.initialize("grip_spike", "adaptive_bt/GripperSpikeCondition", params({ { "stale_after_s", "0.1" } }),
                   f.resources);
  f.gripper->publish(0.0, -1.2, 1.0);
  const ConditionResult stale = spike.check(f.context(0.5, *f.fragile));
  EXPECT_TRUE(stale.sensor_fault);
  EXPECT_THAT(stale.reason, HasSubstr("stale"));
  f.gripper->publish(0.5, -1.2, std::nan(""));
  EXPECT_THAT(spike.check(f.context(0.5, *f.fragile)).reason, HasSubstr("non-finite effort"));
  f.gripper->r.names = { "joint2", "other" };
  const ConditionResult missing = spike.check(f.context(0.5, *f.fragile));
  EXPECT_TRUE(missing.sensor_fault);
  EXPECT_THAT(missing.reason, HasSubstr("'jointGripper' is missing"));
}

TEST(GripperFirmCondition, FirmNearTheSafeGripWithSomethingBetweenTheJaws)
{
  Fixture f;
  conditions::GripperFirmCondition firm;
  firm.initialize("firm_grip", "adaptive_bt/GripperFirmCondition", params({ { "samples", "2" } }), f.resources);
  // 0.45 of the 3.3 N·m limit: firm at 1.485 N·m, not at the 0.6 N·m floor.
  f.gripper->publish(0.002, -1.2, 1.0);
  EXPECT_FALSE(firm.check(f.context(0.002, *f.fragile)).satisfied);
  f.gripper->publish(0.004, -1.2, 1.0);
  EXPECT_FALSE(firm.check(f.context(0.004, *f.fragile)).satisfied);
  f.gripper->publish(0.006, -1.2, 1.6);
  EXPECT_FALSE(firm.check(f.context(0.006, *f.fragile)).satisfied);
  f.gripper->publish(0.008, -1.2, 1.6);
  const ConditionResult done = firm.check(f.context(0.008, *f.fragile));
  EXPECT_TRUE(done.satisfied);
  EXPECT_THAT(done.reason, HasSubstr("at or above the firm 1.485 N·m"));
  // A closed jaw holds nothing, however hard it pushes; a non-number is never firm.
  firm.resetForAttempt();
  f.gripper->publish(0.010, -0.01, 2.0);
  EXPECT_FALSE(firm.check(f.context(0.010, *f.fragile)).satisfied);
  f.gripper->publish(0.012, -0.01, 2.0);
  EXPECT_FALSE(firm.check(f.context(0.012, *f.fragile)).satisfied);
  f.gripper->publish(0.014, std::nan(""), 2.0);
  EXPECT_FALSE(firm.check(f.context(0.014, *f.fragile)).satisfied);
  f.gripper->publish(0.016, -1.2, 2.0);
  EXPECT_FALSE(firm.check(f.context(0.016, *f.fragile)).satisfied);  // the count restarted
  // Without a gripper limit the floor is the firm effort.
  firm.resetForAttempt();
  f.gripper->publish(0.018, -1.2, 0.7);
  EXPECT_FALSE(firm.check(f.context(0.018, *f.robust)).satisfied);
  f.gripper->publish(0.020, -1.2, 0.7);
  EXPECT_TRUE(firm.check(f.context(0.020, *f.robust)).satisfied);
}

TEST(ObjectSlipCondition, FiresWhenTheJawClosesOnOrTheGripFallsButNotOnARelease)
{
  Fixture f;
  conditions::ObjectSlipCondition slip;
  slip.initialize("slip", "adaptive_bt/ObjectSlipCondition", params({ { "debounce_samples", "2" } }), f.resources);
  slip.resetForAttempt();
  double t = 0.0;
  auto check = [&](double position, double effort)
  {
    t += 0.002;
    f.gripper->publish(t, position, effort);
    return slip.check(f.context(t, *f.robust));
  };
  EXPECT_TRUE(check(-1.2, 1.6).satisfied);  // held: where the attempt's first reading is
  EXPECT_TRUE(check(-1.21, 1.6).satisfied);
  // The release: the jaw opens and pushes open.
  EXPECT_TRUE(check(-1.25, -0.2).satisfied);
  EXPECT_TRUE(check(-1.4, -0.2).satisfied);
  EXPECT_TRUE(check(-1.57, -0.2).satisfied);
  // A slip: the jaw moves on towards closed, pushing with what moving it costs.
  slip.resetForAttempt();
  EXPECT_TRUE(check(-1.2, 1.6).satisfied);
  EXPECT_TRUE(check(-1.1, 0.2).satisfied);  // one reading: debounced
  const ConditionResult fired = check(-1.0, 0.2);
  EXPECT_FALSE(fired.satisfied);
  EXPECT_FALSE(fired.sensor_fault);
  EXPECT_THAT(fired.reason, HasSubstr("object slipping: the jaw closed 0.2 rad past where it held the object"));
  // The grip falling while the jaw stays is a slip too.
  slip.resetForAttempt();
  EXPECT_TRUE(check(-1.2, 1.6).satisfied);
  EXPECT_TRUE(check(-1.2, 0.1).satisfied);
  EXPECT_THAT(check(-1.2, 0.1).reason, HasSubstr("the grip effort fell to 0.1 N·m"));
  // A reading it cannot use is a sensor fault.
  f.gripper->publish(t + 0.002, -1.2, std::nan(""));
  const ConditionResult broken = slip.check(f.context(t + 0.002, *f.robust));
  EXPECT_TRUE(broken.sensor_fault);
  EXPECT_THAT(broken.reason, HasSubstr("non-finite"));
}
