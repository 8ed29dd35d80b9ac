#pragma once

#include <ros/ros.h>

#include <string>
#include <utility>

#include "adaptive_bt/nodelets/polled_action_client.h"

namespace adaptive_bt::nodelets
{
/// What a robot interface over one actionlib action (RosDevicePerception, RosMotionPlanner)
/// shares: its PolledActionClient, created lazily, and the calls the executor's readiness
/// check makes before it takes goals. The derived interface sends goals through `client_` and
/// turns its answers into the interface's states.
///
/// Threading: as PolledActionClient (the tick thread; connect() from the executor's readiness
/// timer, which runs on the same queue).
template <class Action>
class PolledActionResource
{
public:
  /// Creates the action client once ROS time is valid (see PolledActionClient); true when it
  /// exists. A request does it too; the executor calls it from its readiness timer.
  bool connect() { return client_.connect(); }
  bool isServerConnected() const { return client_.isServerConnected(); }
  /// The action's resolved name, for messages.
  const std::string& actionName() const { return client_.name(); }

protected:
  PolledActionResource(ros::NodeHandle nh, const std::string& action, double answer_timeout_s)
      : client_(std::move(nh), action, answer_timeout_s)
  {
  }
  ~PolledActionResource() = default;
  PolledActionResource(const PolledActionResource&) = delete;
  PolledActionResource& operator=(const PolledActionResource&) = delete;

  /// The reason a failed answer gives: its status text, or `no_reason` when the server sent
  /// none (the result's own message, when it has one, comes first; the caller checks that).
  static std::string failureText(const typename PolledActionClient<Action>::Answer& answer,
                                 const std::string& no_reason)
  {
    return answer.text.empty() ? no_reason : answer.text;
  }

  /// Mutable: the interfaces take arrived answers in their const state() and result().
  mutable PolledActionClient<Action> client_;
};

}  // namespace adaptive_bt::nodelets
