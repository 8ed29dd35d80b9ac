#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace adaptive_bt::nodelets
{
enum class GoalOutcome
{
  SUCCEEDED,
  ABORTED,
  CANCELED,
};

/// The one goal of an action server that the hardware nodelet's control thread works on, and
/// the hand-over between a goal callback and that thread.
///
/// The goal callback hands the goal over first and accepts it afterwards (setAccepted() must
/// not be called with the nodelet's mutex held, and the goal is only accepted once the
/// hardware has taken it). Between the two, the control thread may already find the goal done;
/// actionlib ignores an outcome sent to a goal that is still PENDING, and the goal would then
/// be accepted and stay ACTIVE for ever. So an outcome for a goal whose acceptance is still in
/// flight is kept here and handed to its goal callback, which sends it right after
/// setAccepted(). Once accepted, outcomes are returned to whoever decided them.
///
/// Goals are named by their goal id, read by the callbacks before they take the mutex, so
/// nothing here calls into actionlib. Threading: every method is called with the nodelet's
/// mutex held; Completion::send() without it. The slot never drops the last copy of a handle
/// (the copy it returns outlives its own), because releasing the last one locks actionlib.
///
/// `Handle` is actionlib's ServerGoalHandle (or a test double) and `Result` its result type.
template <class Handle, class Result>
class GoalSlot
{
public:
  using ResultType = Result;

  /// A goal's final state, to be sent after the nodelet's mutex is released.
  struct Completion
  {
    Handle handle;
    GoalOutcome outcome;
    Result result;
    std::string text;

    void send()
    {
      switch (outcome)
      {
        case GoalOutcome::SUCCEEDED:
          handle.setSucceeded(result, text);
          break;
        case GoalOutcome::ABORTED:
          handle.setAborted(result, text);
          break;
        case GoalOutcome::CANCELED:
          handle.setCanceled(result, text);
          break;
      }
    }
  };

  /// Makes `handle` the active goal, not yet accepted. The goal it replaces is cancelled with
  /// `replaced_result` and `replaced_text`: returned here when it was accepted, else kept for
  /// its own goal callback.
  std::optional<Completion> handOver(const Handle& handle, const std::string& id, const Result& replaced_result,
                                     const std::string& replaced_text)
  {
    std::optional<Completion> replaced = finish(GoalOutcome::CANCELED, replaced_result, replaced_text);
    active_ = Entry { handle, id, false };
    return replaced;
  }

  /// Called by the goal callback right after setAccepted(): from now on outcomes for `id` are
  /// returned to whoever decides them. Returns the outcome decided while its acceptance was in
  /// flight, if any, for the callback to send.
  std::optional<Completion> accept(const std::string& id)
  {
    if (active_ && active_->id == id)
    {
      active_->accepted = true;
      return std::nullopt;
    }
    auto it = std::find_if(awaiting_acceptance_.begin(), awaiting_acceptance_.end(),
                           [&id](const Deferred& d) { return d.id == id; });
    if (it == awaiting_acceptance_.end())
      return std::nullopt;
    std::optional<Completion> completion = std::move(it->completion);
    awaiting_acceptance_.erase(it);
    return completion;
  }

  /// Ends the active goal with `outcome`. Returns the completion to send now; nothing when
  /// there is no active goal, or when its acceptance is in flight (its goal callback sends it).
  std::optional<Completion> finish(GoalOutcome outcome, const Result& result, const std::string& text)
  {
    if (!active_)
      return std::nullopt;
    Completion completion { active_->handle, outcome, result, text };
    const bool accepted = active_->accepted;
    std::string id = std::move(active_->id);
    active_.reset();
    if (accepted)
      return completion;
    awaiting_acceptance_.push_back(Deferred { std::move(id), std::move(completion) });
    return std::nullopt;
  }

  bool hasActive() const { return active_.has_value(); }
  bool isActive(const std::string& id) const { return active_ && active_->id == id; }
  /// The goal is active, or its outcome is decided and waits for its goal callback.
  bool holds(const std::string& id) const
  {
    return isActive(id) || std::any_of(awaiting_acceptance_.begin(), awaiting_acceptance_.end(),
                                       [&id](const Deferred& d) { return d.id == id; });
  }
  /// The active goal's handle once it is accepted (for feedback), else nothing.
  std::optional<Handle> acceptedActive() const
  {
    if (active_ && active_->accepted)
      return active_->handle;
    return std::nullopt;
  }

private:
  struct Entry
  {
    Handle handle;
    std::string id;
    bool accepted;
  };
  struct Deferred
  {
    std::string id;
    Completion completion;
  };
  std::optional<Entry> active_;
  std::vector<Deferred> awaiting_acceptance_;
};

}  // namespace adaptive_bt::nodelets
