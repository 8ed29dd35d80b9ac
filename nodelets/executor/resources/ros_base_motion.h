#pragma once

#include <actionlib/client/simple_action_client.h>
#include <ros/node_handle.h>

#include <memory>
#include <string>

#include "adaptive_bt/NavigateBaseAction.h"
#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::nodelets
{
/// BaseMotion as an actionlib client of the hardware nodelet's `base/navigate`, in the states
/// of the lockstep SimBaseMotion: start() refuses a pose that is not finite (the same message)
/// and is RUNNING at once; SUCCEEDED on arrival; cancel() is CANCELED at once and stops the
/// base where it is. A walk the hardware ends otherwise (replaced, a fault) is FAILED with why.
/// The action client is created by connect() (see RosArmMotion).
/// Threading: tick thread; the client's callbacks are served by the same callback queue.
class RosBaseMotion : public BaseMotion
{
public:
  RosBaseMotion(ros::NodeHandle& nh, const std::string& action);

  std::string start(double x_m, double y_m, double yaw_rad) override;
  MotionStatus status() const override { return status_; }
  void cancel() override;

  /// Creates the action client once ROS time is valid; true when it exists.
  bool connect();
  bool isServerConnected() const { return client_ && client_->isServerConnected(); }
  const std::string& actionName() const { return action_; }

private:
  ros::NodeHandle nh_;
  std::unique_ptr<actionlib::SimpleActionClient<adaptive_bt::NavigateBaseAction>> client_;
  std::string action_;
  MotionStatus status_;
};

}  // namespace adaptive_bt::nodelets
