#pragma once

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace adaptive_bt::nodelets
{
/// One goal at a time to an actionlib server, for a robot interface whose methods run on the
/// tick thread and must not block: send() and cancel() only publish, poll() only looks.
///
/// - Answers arrive through `nh`'s callback queue, on whatever thread spins it (the executor's
///   spinner); they are handed to the tick thread under a mutex and taken by poll().
/// - A newer goal replaces the one in flight: the server preempts the old one, and an answer
///   that still comes for it is dropped (goals are numbered), as is any answer after cancel().
/// - A goal unanswered for `answer_timeout_s` of ROS time is cancelled and answered LOST with a
///   message naming the action, so a dead server cannot leave a request pending for ever.
/// - The actionlib client is created once ROS time is valid (in the constructor if it is, else
///   by connect() or the first send()): its constructor waits for a valid time, and under
///   /use_sim_time in a nodelet manager that would block the manager's loading thread before
///   the hardware nodelet that publishes /clock is loaded (docs/executor.md, "Ticking").
///
/// Threading: send(), cancel() and poll() on one thread (the tick thread).
template <class Action>
class PolledActionClient
{
public:
  using Client = actionlib::SimpleActionClient<Action>;
  using Goal = typename Action::_action_goal_type::_goal_type;
  using ResultConstPtr = boost::shared_ptr<const typename Action::_action_result_type::_result_type>;
  using GoalState = actionlib::SimpleClientGoalState;

  struct Answer
  {
    typename GoalState::StateEnum state = GoalState::LOST;
    ResultConstPtr result;  ///< null when the server sent none (lost, timed out)
    std::string text;       ///< the goal status text, or why there was no answer
  };

  PolledActionClient(ros::NodeHandle nh, const std::string& action, double answer_timeout_s)
      : nh_(std::move(nh)), action_(action), name_(nh_.resolveName(action)), timeout_s_(answer_timeout_s)
  {
    connect();
  }

  /// Creates the actionlib client once ROS time is valid (no spin thread: answers come through
  /// `nh`'s queue); true when it exists.
  bool connect()
  {
    if (!client_ && ros::Time::isValid())
      client_ = std::make_unique<Client>(nh_, action_, false);
    return client_ != nullptr;
  }

  bool isServerConnected() const { return client_ && client_->isServerConnected(); }

  /// The action's resolved name, for messages.
  const std::string& name() const { return name_; }

  /// Sends `goal`, replacing the one in flight. "" when sent, else why not (no server).
  std::string send(const Goal& goal)
  {
    if (!connect())
      return "the action server '" + name_ + "' cannot be reached yet: ROS time is not valid (no /clock under " +
             "/use_sim_time)";
    if (!client_->isServerConnected())
      return "the action server '" + name_ + "' is not connected (is its nodelet running?)";
    uint64_t number = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      number = ++sent_;
      answer_.reset();
    }
    sent_at_ = ros::Time::now();
    pending_ = true;
    // Called on the spinner's thread; never with our mutex held while calling into actionlib.
    client_->sendGoal(goal,
                      [this, number](const GoalState& state, const ResultConstPtr& result) {
                        deliver(number, Answer { state.state_, result, state.getText() });
                      });
    return "";
  }

  /// Cancels the goal in flight (if any); its answer will not be delivered.
  void cancel()
  {
    if (!pending_)
      return;
    pending_ = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++sent_;  // whatever still comes is for a goal nobody waits for
      answer_.reset();
    }
    client_->cancelGoal();
  }

  bool pending() const { return pending_; }

  /// The answer to the goal in flight once it is there (then the goal is no longer pending),
  /// or a LOST answer once it has waited `answer_timeout_s`.
  std::optional<Answer> poll()
  {
    if (!pending_)
      return std::nullopt;
    std::optional<Answer> answer;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      answer.swap(answer_);
    }
    if (!answer && (ros::Time::now() - sent_at_).toSec() > timeout_s_)
    {
      cancel();
      answer = Answer { GoalState::LOST, nullptr,
                        "no answer from '" + name_ + "' within " + std::to_string(timeout_s_) + " s" };
    }
    if (answer)
      pending_ = false;
    return answer;
  }

private:
  void deliver(uint64_t number, Answer answer)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (number == sent_)
      answer_ = std::move(answer);
  }

  ros::NodeHandle nh_;
  std::string action_;
  std::string name_;
  std::unique_ptr<Client> client_;
  double timeout_s_;
  std::mutex mutex_;
  uint64_t sent_ = 0;             // under mutex_: the number of the goal answers are for
  std::optional<Answer> answer_;  // under mutex_
  bool pending_ = false;          // tick thread
  ros::Time sent_at_;             // tick thread
};

}  // namespace adaptive_bt::nodelets
