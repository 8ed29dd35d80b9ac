// GoalSlot: the hand-over of a goal between a goal callback and the hardware nodelet's control
// thread, with a goal handle that records what was sent to it.
#include "goal_slot.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace
{
using adaptive_bt::nodelets::GoalOutcome;

struct FakeResult
{
  int code = 0;
};

/// Records the calls a goal handle gets ("succeeded 7 done"), shared by its copies.
class FakeHandle
{
public:
  explicit FakeHandle(std::shared_ptr<std::vector<std::string>> log) : log_(std::move(log)) {}
  void setSucceeded(const FakeResult& r, const std::string& text) { record("succeeded", r, text); }
  void setAborted(const FakeResult& r, const std::string& text) { record("aborted", r, text); }
  void setCanceled(const FakeResult& r, const std::string& text) { record("canceled", r, text); }

private:
  void record(const std::string& what, const FakeResult& r, const std::string& text)
  {
    log_->push_back(what + " " + std::to_string(r.code) + " " + text);
  }
  std::shared_ptr<std::vector<std::string>> log_;
};

using Slot = adaptive_bt::nodelets::GoalSlot<FakeHandle, FakeResult>;
using Log = std::vector<std::string>;

struct Goal
{
  std::shared_ptr<Log> log = std::make_shared<Log>();
  FakeHandle handle { log };
};

void send(std::optional<Slot::Completion> completion)
{
  ASSERT_TRUE(completion.has_value());
  completion->send();
}

}  // namespace

TEST(GoalSlot, AnOutcomeDecidedBeforeAcceptanceGoesToTheGoalCallback)
{
  Slot slot;
  Goal a;
  EXPECT_FALSE(slot.handOver(a.handle, "a", FakeResult { -3 }, "replaced"));
  EXPECT_TRUE(slot.isActive("a"));
  EXPECT_FALSE(slot.acceptedActive()) << "no feedback before the goal is accepted";

  // The control thread finds the goal done before its callback has accepted it.
  EXPECT_FALSE(slot.finish(GoalOutcome::SUCCEEDED, FakeResult { 7 }, "done"));
  EXPECT_TRUE(a.log->empty());
  EXPECT_FALSE(slot.hasActive());
  EXPECT_TRUE(slot.holds("a"));

  send(slot.accept("a"));
  EXPECT_EQ(*a.log, Log({ "succeeded 7 done" }));
  EXPECT_FALSE(slot.holds("a"));
  EXPECT_FALSE(slot.accept("a")) << "an outcome is handed over once";
}

TEST(GoalSlot, AfterAcceptanceTheOutcomeIsReturnedAtOnce)
{
  Slot slot;
  Goal a;
  slot.handOver(a.handle, "a", FakeResult {}, "");
  EXPECT_FALSE(slot.accept("a"));
  EXPECT_TRUE(slot.acceptedActive());
  send(slot.finish(GoalOutcome::ABORTED, FakeResult { -2 }, "overload"));
  EXPECT_EQ(*a.log, Log({ "aborted -2 overload" }));
  EXPECT_FALSE(slot.finish(GoalOutcome::ABORTED, FakeResult {}, "")) << "no active goal any more";
}

TEST(GoalSlot, ANewerGoalCancelsTheOneItReplaces)
{
  Slot slot;
  Goal a, b, c;
  slot.handOver(a.handle, "a", FakeResult {}, "");
  slot.accept("a");
  send(slot.handOver(b.handle, "b", FakeResult { -3 }, "replaced"));
  EXPECT_EQ(*a.log, Log({ "canceled -3 replaced" }));
  EXPECT_TRUE(slot.isActive("b"));

  // b is replaced before its callback accepted it: the cancel waits for that callback.
  EXPECT_FALSE(slot.handOver(c.handle, "c", FakeResult { -3 }, "replaced"));
  EXPECT_TRUE(b.log->empty());
  EXPECT_TRUE(slot.holds("b"));
  EXPECT_TRUE(slot.isActive("c"));
  send(slot.accept("b"));
  EXPECT_EQ(*b.log, Log({ "canceled -3 replaced" }));
  EXPECT_FALSE(slot.accept("c"));
  EXPECT_TRUE(slot.isActive("c"));
}

TEST(GoalSlot, CompletionsSendTheirOutcome)
{
  Goal a;
  Slot::Completion { a.handle, GoalOutcome::SUCCEEDED, FakeResult { 1 }, "s" }.send();
  Slot::Completion { a.handle, GoalOutcome::ABORTED, FakeResult { 2 }, "a" }.send();
  Slot::Completion { a.handle, GoalOutcome::CANCELED, FakeResult { 3 }, "c" }.send();
  EXPECT_EQ(*a.log, Log({ "succeeded 1 s", "aborted 2 a", "canceled 3 c" }));
}

TEST(GoalSlot, UnknownGoalsAreNotHeld)
{
  Slot slot;
  EXPECT_FALSE(slot.accept("x"));
  EXPECT_FALSE(slot.holds("x"));
  EXPECT_FALSE(slot.isActive("x"));
  EXPECT_FALSE(slot.hasActive());
}
