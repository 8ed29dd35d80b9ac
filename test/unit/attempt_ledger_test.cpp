// The attempt accounting of the paper's protocol, without a tree or a store.

#include "adaptive_bt/runtime/attempt_ledger.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "adaptive_bt/core/exceptions.h"

using namespace adaptive_bt;

namespace
{
using Decisions = std::vector<AttemptLedger::Decision>;

bool same(const Decisions& got, const Decisions& want)
{
  if (got.size() != want.size())
    return false;
  for (size_t i = 0; i < got.size(); ++i)
    if (got[i].attempt_index != want[i].attempt_index || got[i].counted != want[i].counted)
      return false;
  return true;
}

}  // namespace

TEST(AttemptLedger, CountedFailuresUseUpTheAttempts)
{
  AttemptLedger ledger;
  ledger.beginTrial(2, 40);
  EXPECT_TRUE(same(ledger.endAttempt("low", ReattemptCause::COUNTED), { { 0, true } }));
  EXPECT_FALSE(ledger.attemptsExhausted());
  EXPECT_TRUE(same(ledger.endAttempt("low", ReattemptCause::COUNTED), { { 1, true } }));
  EXPECT_TRUE(ledger.attemptsExhausted());
  EXPECT_EQ(ledger.countedAttempts(), 2);
  EXPECT_EQ(ledger.exhaustedReason(), "attempts exhausted: 2 counted attempts of 2 allowed");
}

TEST(AttemptLedger, RegraspsAndFinishedMotionsNeverCount)
{
  AttemptLedger ledger;
  ledger.beginTrial(1, 3);
  EXPECT_TRUE(same(ledger.endAttempt("low", ReattemptCause::REGRASP), { { 0, false } }));
  EXPECT_TRUE(same(ledger.endAttempt("low", ReattemptCause::NOT_COUNTED), { { 1, false } }));
  EXPECT_EQ(ledger.countedAttempts(), 0);
  EXPECT_FALSE(ledger.tooManyAttempts());
  ledger.endAttempt("low", ReattemptCause::REGRASP);
  EXPECT_TRUE(ledger.tooManyAttempts());  // the guard against endless regrasps
  EXPECT_EQ(ledger.tooManyReason(), "too many re-attempts: 3 attempts in all (max_total_attempts=3)");
}

TEST(AttemptLedger, AStrategySwitchCountsOnlyWhenTheSameStrategyComesBack)
{
  AttemptLedger ledger;
  ledger.beginTrial(5, 100);
  EXPECT_TRUE(ledger.endAttempt("low", ReattemptCause::STRATEGY_SWITCH).empty());
  EXPECT_FALSE(ledger.counted(0).has_value());
  EXPECT_TRUE(same(ledger.strategySelected("high"), { { 0, false } }));  // it switched: free
  EXPECT_EQ(ledger.countedAttempts(), 0);

  ledger.endAttempt("high", ReattemptCause::STRATEGY_SWITCH);
  EXPECT_TRUE(same(ledger.strategySelected("high"), { { 1, true } }));  // the same again: counts
  EXPECT_EQ(ledger.countedAttempts(), 1);
  EXPECT_TRUE(ledger.strategySelected("low").empty());  // nothing pending any more
}

TEST(AttemptLedger, APendingSwitchCountsWhenTheTrialEnds)
{
  AttemptLedger ledger;
  ledger.beginTrial(5, 100);
  ledger.endAttempt("low", ReattemptCause::STRATEGY_SWITCH);
  EXPECT_TRUE(same(ledger.trialEnded(), { { 0, true } }));
  EXPECT_EQ(ledger.counted(0), std::optional<bool>(true));
  EXPECT_TRUE(ledger.trialEnded().empty());
}

TEST(AttemptLedger, ASetupFailureBetweenASwitchAndItsSelectionKeepsTheSwitchPending)
{
  AttemptLedger ledger;
  ledger.beginTrial(5, 100);
  ledger.endAttempt("low", ReattemptCause::STRATEGY_SWITCH);
  EXPECT_TRUE(same(ledger.endAttempt("", ReattemptCause::COUNTED), { { 1, true } }));
  EXPECT_TRUE(same(ledger.strategySelected("high"), { { 0, false } }));
  EXPECT_EQ(ledger.countedAttempts(), 1);
}

TEST(AttemptLedger, ANewTrialStartsFromNothingAndBadLimitsAreRefused)
{
  AttemptLedger ledger;
  ledger.beginTrial(1, 20);
  ledger.endAttempt("low", ReattemptCause::COUNTED);
  ledger.beginTrial(1, 20);
  EXPECT_EQ(ledger.countedAttempts(), 0);
  EXPECT_EQ(ledger.totalAttempts(), 0);
  EXPECT_THROW(ledger.beginTrial(0, 20), LogicError);
  EXPECT_THROW(ledger.beginTrial(5, 4), LogicError);
}
