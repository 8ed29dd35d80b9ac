#pragma once

#include <string>
#include <vector>

#include "adaptive_bt/report/trial_record.h"

namespace adaptive_bt::report
{
/// `attempts.md`: a heading `title`, then per trial a summary line and the attempt table
/// (attempt, strategy, outcome, the condition that ended it, duration, peak effort vs the
/// active limit on the joint that came closest to it, counted or not, the reason).
std::string attemptTableMarkdown(const std::string& title, const std::vector<TrialRecord>& trials);

/// The joint the trial came closest to a limit on over all its attempts (largest peak
/// |effort| / limit); without limits, the joint with the largest |effort|; "" without samples.
std::string trialLimitingJoint(const TrialRecord& trial);

/// `timeline.json`, what tools/plot_timeline.py draws: per trial its limiting joint and, per
/// attempt, its strategy, outcome, condition, counted, start and duration (s since the trial's
/// first attempt started), that joint's active limit (null without one) and its effort trace.
std::string timelineJson(const std::string& title, const std::vector<TrialRecord>& trials);

}  // namespace adaptive_bt::report
