// The shipped conditions against a scripted joint-state stream: debouncing counts readings, not
// checks; stale, missing and non-finite data fire; the effort signature counts each reading once;
// the sensor-health condition fires a sensor fault on every kind of unusable reading.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/conditions/effort_limit_condition.h"
#include "adaptive_bt/conditions/effort_signature_condition.h"
#include "adaptive_bt/conditions/sensor_health_condition.h"
#include "adaptive_bt/conditions/task_goal_reached_condition.h"
#include "adaptive_bt/strategies/subtree_strategy.h"

using namespace adaptive_bt;
using ::testing::HasSubstr;

namespace
{
ParameterMap params(std::map<std::string, std::string> values)
{
  return ParameterMap(std::move(values));
}

struct Stream : public JointStateSource
{
  JointStateReading r;
  Stream()
  {
    r.names = { "elbow", "wrist" };
    r.effort_nm = { 0.0, 0.0 };
    r.stamp_s = 0.0;
  }
  const JointStateReading& latest() const override { return r; }
  /// A new reading: wrist effort `wrist_nm`, stamped `t_s`.
  void publish(double t_s, double wrist_nm)
  {
    r.stamp_s = t_s;
    r.effort_nm = { 0.0, wrist_nm };
  }
};

struct Fixture
{
  std::shared_ptr<Stream> stream = std::make_shared<Stream>();
  ResourceRegistry resources;
  std::shared_ptr<Strategy> strategy = std::make_shared<strategies::SubtreeStrategy>();
  std::string task = "t";
  Fixture()
  {
    resources.add<JointStateSource>(stream);
    strategy->initialize("low", "adaptive_bt/SubtreeStrategy",
                         params({ { "tree", "T" }, { "joints", "wrist" }, { "effort_limits_nm", "10" } }), resources);
  }
  ConditionContext context(double now_s) const
  {
    ConditionContext c;
    c.task = &task;
    c.active_strategy = strategy.get();
    c.now_s = now_s;
    return c;
  }
};

}  // namespace

TEST(EffortLimitCondition, DebounceCountsNewReadingsNotChecks)
{
  Fixture f;
  conditions::EffortLimitCondition limit;
  limit.initialize("limit", "adaptive_bt/EffortLimitCondition", params({ { "debounce_samples", "3" } }), f.resources);
  limit.resetForAttempt();
  f.stream->publish(0.002, 12.0);
  // Ticking five times on one over-limit reading is one reading, not five.
  for (int i = 0; i < 5; ++i)
    EXPECT_TRUE(limit.check(f.context(0.002)).satisfied) << "check " << i;
  f.stream->publish(0.004, 12.0);
  EXPECT_TRUE(limit.check(f.context(0.004)).satisfied);
  EXPECT_TRUE(limit.check(f.context(0.004)).satisfied);
  f.stream->publish(0.006, 12.0);
  const ConditionResult third = limit.check(f.context(0.006));
  EXPECT_FALSE(third.satisfied);
  EXPECT_THAT(third.reason, HasSubstr("wrist effort 12 Nm > safe limit 10 Nm of low"));
  EXPECT_FALSE(limit.check(f.context(0.006)).satisfied);  // still violated on the same reading
}

TEST(EffortLimitCondition, AReadingBelowTheLimitRestartsTheCount)
{
  Fixture f;
  conditions::EffortLimitCondition limit;
  limit.initialize("limit", "adaptive_bt/EffortLimitCondition", params({ { "debounce_samples", "2" } }), f.resources);
  f.stream->publish(0.002, 12.0);
  EXPECT_TRUE(limit.check(f.context(0.002)).satisfied);
  f.stream->publish(0.004, 5.0);
  EXPECT_TRUE(limit.check(f.context(0.004)).satisfied);
  f.stream->publish(0.006, 12.0);
  EXPECT_TRUE(limit.check(f.context(0.006)).satisfied);
  f.stream->publish(0.008, 12.0);
  EXPECT_FALSE(limit.check(f.context(0.008)).satisfied);
  limit.resetForAttempt();
  EXPECT_TRUE(limit.check(f.context(0.008)).satisfied);  // a new attempt starts from zero
}

TEST(EffortLimitCondition, NoDataIsNotSafe)
{
  Fixture f;
  conditions::EffortLimitCondition limit;
  limit.initialize("limit", "adaptive_bt/EffortLimitCondition", params({ { "stale_after_s", "0.1" } }), f.resources);
  f.stream->publish(0.0, 1.0);
  EXPECT_THAT(limit.check(f.context(0.5)).reason, HasSubstr("joint state is stale: 0.5 s old"));
  f.stream->r.effort_nm = { 0.0, std::nan("") };
  EXPECT_THAT(limit.check(f.context(0.0)).reason, HasSubstr("'wrist' reports a non-finite effort"));
  f.stream->r.names = { "elbow", "wrist2" };
  EXPECT_THAT(limit.check(f.context(0.0)).reason, HasSubstr("'wrist' is missing from the joint state"));
  f.stream->r.names = { "elbow", "wrist" };
  f.stream->r.effort_nm = { 0.0 };  // shorter than the names
  EXPECT_FALSE(limit.check(f.context(0.0)).satisfied);
  f.stream->r.stamp_s = -1.0;
  EXPECT_THAT(limit.check(f.context(0.0)).reason, HasSubstr("no joint state received yet"));
}

// What cannot be judged is a sensor fault (not counted, not learned from); a reading over the
// limit is the strategy's.
TEST(EffortLimitCondition, UnusableDataIsASensorFaultAnEffortOverTheLimitIsNot)
{
  Fixture f;
  conditions::EffortLimitCondition limit;
  limit.initialize("limit", "adaptive_bt/EffortLimitCondition", params({ { "stale_after_s", "0.1" } }), f.resources);
  f.stream->r.stamp_s = -1.0;
  EXPECT_TRUE(limit.check(f.context(0.0)).sensor_fault);  // nothing received
  f.stream->publish(0.0, 1.0);
  const ConditionResult stale = limit.check(f.context(0.5));
  EXPECT_FALSE(stale.satisfied);
  EXPECT_TRUE(stale.sensor_fault);
  f.stream->r.effort_nm = { 0.0, std::nan("") };
  EXPECT_TRUE(limit.check(f.context(0.0)).sensor_fault);
  f.stream->r.names = { "elbow", "wrist2" };
  EXPECT_TRUE(limit.check(f.context(0.0)).sensor_fault);
  f.stream->r.names = { "elbow", "wrist" };
  f.stream->publish(0.01, 100.0);  // far over the wrist's limit, fresh
  const ConditionResult over = limit.check(f.context(0.01));
  EXPECT_FALSE(over.satisfied);
  EXPECT_FALSE(over.sensor_fault);
  EXPECT_THAT(over.reason, HasSubstr("> safe limit"));
}

TEST(EffortSignatureCondition, CountsEachReadingOnce)
{
  Fixture f;
  conditions::EffortSignatureCondition tight;
  tight.initialize("tight", "adaptive_bt/EffortSignatureCondition",
                   params({ { "joint", "wrist" }, { "threshold_nm", "3" }, { "samples", "2" } }), f.resources);
  f.stream->publish(0.002, 3.5);
  EXPECT_FALSE(tight.check(f.context(0.002)).satisfied);
  EXPECT_FALSE(tight.check(f.context(0.002)).satisfied);
  f.stream->publish(0.004, 3.5);
  EXPECT_TRUE(tight.check(f.context(0.004)).satisfied);
  EXPECT_TRUE(tight.check(f.context(0.004)).satisfied);
}

namespace
{
std::shared_ptr<conditions::SensorHealthCondition> healthCondition(Fixture& f,
                                                                   std::map<std::string, std::string> extra = {})
{
  auto c = std::make_shared<conditions::SensorHealthCondition>();
  std::map<std::string, std::string> values = { { "joints", "elbow;wrist" },       { "stale_after_s", "0.1" },
                                                { "position_min_rad", "-1;-2" },   { "position_max_rad", "1;2" },
                                                { "position_margin_rad", "0.05" }, { "max_abs_velocity_rad_s", "3" },
                                                { "max_abs_effort_nm", "30;10" } };
  for (auto& [k, v] : extra)
    values[k] = v;
  c->initialize("health", "adaptive_bt/SensorHealthCondition", params(values), f.resources);
  return c;
}

void healthyReading(Stream& s, double t_s)
{
  s.r.stamp_s = t_s;
  s.r.names = { "elbow", "wrist" };
  s.r.position_rad = { 0.5, -1.5 };
  s.r.velocity_rad_s = { 0.1, -0.2 };
  s.r.effort_nm = { 5.0, -2.0 };
}
}  // namespace

TEST(SensorHealthCondition, AHealthyReadingPasses)
{
  Fixture f;
  auto health = healthCondition(f);
  healthyReading(*f.stream, 1.0);
  EXPECT_TRUE(health->check(f.context(1.05)).satisfied);
  // At a limit plus less than the margin: still a reading the sensor can give.
  f.stream->r.position_rad = { 1.04, -2.04 };
  EXPECT_TRUE(health->check(f.context(1.05)).satisfied);
}

TEST(SensorHealthCondition, EveryKindOfUnusableReadingIsASensorFaultThatSaysWhat)
{
  Fixture f;
  auto health = healthCondition(f);
  const auto expectFault = [&](double now_s, const std::string& what)
  {
    const ConditionResult r = health->check(f.context(now_s));
    EXPECT_FALSE(r.satisfied) << what;
    EXPECT_TRUE(r.sensor_fault) << what;
    EXPECT_THAT(r.reason, HasSubstr(what));
  };
  f.stream->r.stamp_s = -1.0;
  expectFault(0.0, "no joint state received yet");
  healthyReading(*f.stream, 1.0);
  expectFault(1.2, "joint state is stale: 0.2 s old (limit 0.1 s)");
  healthyReading(*f.stream, 1.0);
  f.stream->r.names = { "elbow", "wrist2" };
  expectFault(1.0, "joint 'wrist' is missing from the joint state");
  healthyReading(*f.stream, 1.0);
  f.stream->r.velocity_rad_s = { std::nan(""), 0.0 };
  expectFault(1.0, "joint 'elbow' reports a value that is not a number");
  healthyReading(*f.stream, 1.0);
  f.stream->r.effort_nm = { 5.0 };  // shorter than the names
  expectFault(1.0, "joint 'wrist' reports a value that is not a number");
  healthyReading(*f.stream, 1.0);
  f.stream->r.position_rad = { 1.2, 0.0 };
  expectFault(1.0, "joint 'elbow' position 1.2 rad is out of its range [-1, 1] rad");
  healthyReading(*f.stream, 1.0);
  f.stream->r.velocity_rad_s = { 0.0, -3.5 };
  expectFault(1.0, "joint 'wrist' velocity -3.5 rad/s is beyond the sensor's ±3 rad/s");
  healthyReading(*f.stream, 1.0);
  f.stream->r.effort_nm = { 5.0, 10.5 };
  expectFault(1.0, "joint 'wrist' effort 10.5 Nm is beyond the sensor's ±10 Nm");
}

TEST(SensorHealthCondition, RangesAreOptionalAndBadParametersFailAtLoad)
{
  Fixture f;
  auto bare = std::make_shared<conditions::SensorHealthCondition>();
  bare->initialize("bare", "adaptive_bt/SensorHealthCondition", params({ { "joints", "wrist" } }), f.resources);
  healthyReading(*f.stream, 1.0);
  f.stream->r.position_rad = { 100.0, 100.0 };
  f.stream->r.effort_nm = { 1e6, 1e6 };
  EXPECT_TRUE(bare->check(f.context(1.0)).satisfied);  // no range given: only staleness and NaN

  const auto loadError = [&](std::map<std::string, std::string> extra)
  {
    try
    {
      healthCondition(f, std::move(extra));
    }
    catch (const std::exception& ex)
    {
      return std::string(ex.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_THAT(loadError({ { "max_abs_effort_nm", "1;2;3" } }),
              HasSubstr("'max_abs_effort_nm' has 3 values for 2 joints"));
  EXPECT_THAT(loadError({ { "position_min_rad", "-1;3" } }),
              HasSubstr("joint 'wrist' has position_min_rad >= position_max_rad"));
  EXPECT_THAT(loadError({ { "stale_after_s", "0" } }), HasSubstr("stale_after_s must be a positive number"));
  EXPECT_THAT(loadError({ { "joints", "" } }), HasSubstr("joints"));
}

TEST(TaskGoalReachedCondition, DoneOnlyOnAKnownStateAtItsGoal)
{
  Fixture f;
  conditions::TaskGoalReachedCondition c;
  c.initialize("valve_open", "adaptive_bt/TaskGoalReachedCondition", params({ { "tolerance", "0.01" } }), f.resources);
  ConditionContext ctx = f.context(0.0);
  EXPECT_FALSE(c.check(ctx).satisfied);  // no task state: nobody can tell
  TaskState s;
  s.goal = 3.0;
  s.value = 2.5;
  ctx.task_state = &s;
  EXPECT_FALSE(c.check(ctx).satisfied);
  s.value = 2.995;
  const ConditionResult done = c.check(ctx);
  EXPECT_TRUE(done.satisfied);
  EXPECT_THAT(done.reason, HasSubstr("reached its goal 3"));
  s.known = false;  // the same value as a default, not a measurement
  EXPECT_FALSE(c.check(ctx).satisfied);
}

TEST(TaskGoalReachedCondition, AStrategyFilterNeedsARunningStrategyOfTheList)
{
  Fixture f;
  conditions::TaskGoalReachedCondition c;
  c.initialize("valve_open", "adaptive_bt/TaskGoalReachedCondition", params({ { "strategies", "high" } }), f.resources);
  TaskState s;
  s.goal = 1.0;
  s.value = 1.0;
  ConditionContext ctx = f.context(0.0);
  ctx.task_state = &s;
  EXPECT_FALSE(c.check(ctx).satisfied);  // "low" runs
  ctx.active_strategy = nullptr;
  EXPECT_FALSE(c.check(ctx).satisfied);
  conditions::TaskGoalReachedCondition misspelt;
  EXPECT_THROW(misspelt.initialize("x", "adaptive_bt/TaskGoalReachedCondition", params({ { "reached_when", "above" } }),
                                   f.resources),
               RuntimeError);
}
