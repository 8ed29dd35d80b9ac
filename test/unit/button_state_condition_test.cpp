// ButtonStateCondition against a scripted device-state stream: it completes the task only on the
// latch it was asked for, counts each reading once, and fails closed (not done, a sensor fault
// with its reason) on a missing, stale or non-finite reading.

#include "adaptive_bt/conditions/button_state_condition.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
struct ButtonStream : public DeviceStateSource
{
  DeviceReading r;
  DeviceReading latest() const override { return r; }
  void publish(double t_s, bool latched, double stroke_m)
  {
    r.stamp_s = t_s;
    r.engaged = latched;
    r.stroke_m = stroke_m;
  }
};

struct Fixture
{
  std::shared_ptr<ButtonStream> stream = std::make_shared<ButtonStream>();
  ResourceRegistry resources;
  std::string task = "t";
  Fixture() { resources.add<DeviceStateSource>(stream); }
  std::shared_ptr<conditions::ButtonStateCondition> make(std::map<std::string, std::string> values)
  {
    auto c = std::make_shared<conditions::ButtonStateCondition>();
    c->initialize("button", "adaptive_bt/ButtonStateCondition", ParameterMap(std::move(values)), resources);
    return c;
  }
  ConditionContext at(double now_s) const
  {
    ConditionContext c;
    c.task = &task;
    c.now_s = now_s;
    return c;
  }
};
}  // namespace

TEST(ButtonStateCondition, PressedIsDoneOnlyOnceTheLatchIsMeasured)
{
  Fixture f;
  auto pressed = f.make({ { "state", "pressed" } });
  EXPECT_EQ(pressed->kind(), ConditionKind::TASK);
  f.stream->publish(0.0, false, 0.004);
  EXPECT_FALSE(pressed->check(f.at(0.0)).satisfied);
  f.stream->publish(0.01, true, 0.0056);
  const ConditionResult done = pressed->check(f.at(0.01));
  EXPECT_TRUE(done.satisfied);
  EXPECT_THAT(done.reason, HasSubstr("latched down"));
  EXPECT_THAT(done.reason, HasSubstr("5.6 mm"));
}

TEST(ButtonStateCondition, ReleasedIsDoneWhenTheLatchLetsGo)
{
  Fixture f;
  auto released = f.make({ { "state", "released" } });
  f.stream->publish(0.0, true, 0.0055);
  EXPECT_FALSE(released->check(f.at(0.0)).satisfied);
  f.stream->publish(0.01, false, 0.0);
  const ConditionResult done = released->check(f.at(0.01));
  EXPECT_TRUE(done.satisfied);
  EXPECT_THAT(done.reason, HasSubstr("released"));
}

TEST(ButtonStateCondition, CountsEachReadingOnce)
{
  Fixture f;
  auto pressed = f.make({ { "state", "pressed" }, { "samples", "3" } });
  f.stream->publish(0.0, true, 0.006);
  for (int i = 0; i < 5; ++i)
    EXPECT_FALSE(pressed->check(f.at(0.0)).satisfied) << "the same reading checked again";
  f.stream->publish(0.01, true, 0.006);
  EXPECT_FALSE(pressed->check(f.at(0.01)).satisfied);
  f.stream->publish(0.02, true, 0.006);
  EXPECT_TRUE(pressed->check(f.at(0.02)).satisfied);
  pressed->resetForAttempt();
  EXPECT_FALSE(pressed->check(f.at(0.02)).satisfied) << "a new attempt counts afresh";
}

TEST(ButtonStateCondition, FailsClosedOnMissingStaleOrNonFiniteState)
{
  Fixture f;
  auto pressed = f.make({ { "state", "pressed" }, { "stale_after_s", "0.1" } });
  ConditionResult r = pressed->check(f.at(0.0));
  EXPECT_FALSE(r.satisfied);
  EXPECT_TRUE(r.sensor_fault);
  EXPECT_THAT(r.reason, HasSubstr("no button state received"));

  f.stream->publish(0.0, true, 0.006);
  r = pressed->check(f.at(0.5));
  EXPECT_FALSE(r.satisfied) << "a latch seen 0.5 s ago is no proof it is latched now";
  EXPECT_TRUE(r.sensor_fault);
  EXPECT_THAT(r.reason, HasSubstr("stale: 0.5 s old (limit 0.1 s)"));

  f.stream->publish(0.6, true, std::numeric_limits<double>::quiet_NaN());
  r = pressed->check(f.at(0.6));
  EXPECT_FALSE(r.satisfied);
  EXPECT_TRUE(r.sensor_fault);
  EXPECT_THAT(r.reason, HasSubstr("non-finite stroke"));
}

TEST(ButtonStateCondition, RejectsAnUnknownState)
{
  Fixture f;
  try
  {
    f.make({ { "state", "half" } });
    FAIL() << "expected a RuntimeError";
  }
  catch (const RuntimeError& e)
  {
    EXPECT_THAT(e.what(), HasSubstr("state must be 'pressed' or 'released', got 'half'"));
  }
}
