#include "adaptive_bt/nodelets/ros_device_perception.h"

#include <algorithm>

#include "adaptive_bt/nodelets/ros_conversions.h"

namespace adaptive_bt::nodelets
{
RosDevicePerception::RosDevicePerception(ros::NodeHandle nh, const std::string& action, double answer_timeout_s)
    : PolledActionResource(nh, action, answer_timeout_s), nh_(std::move(nh))
{
  // The list is read off the tick thread: a parameter read is a call to the master.
  devices_timer_ = nh_.createWallTimer(ros::WallDuration(0.2), [this](const ros::WallTimerEvent&) { readDevicesCb(); });
}

void RosDevicePerception::readDevicesCb()
{
  std::vector<std::string> devices;
  if (!nh_.getParam(actionName() + "/devices", devices) || devices.empty())
    return;
  devices_timer_.stop();
  std::lock_guard<std::mutex> lock(devices_mutex_);
  devices_ = std::move(devices);
}

std::string RosDevicePerception::request(const std::string& device)
{
  {
    std::lock_guard<std::mutex> lock(devices_mutex_);
    if (!devices_.empty() && std::find(devices_.begin(), devices_.end(), device) == devices_.end())
      return unknownDeviceMessage(device, devices_);
  }
  adaptive_bt::PerceiveDeviceGoal goal;
  goal.device = device;
  if (auto why = client_.send(goal); !why.empty())
    return why;
  device_ = device;
  state_ = State::PENDING;
  return "";
}

void RosDevicePerception::settle() const
{
  if (state_ != State::PENDING)
    return;
  auto answer = client_.poll();
  if (!answer)
    return;
  using GoalState = actionlib::SimpleClientGoalState;
  if (answer->result)
    result_ = fromMsg(answer->result->observation);
  else
  {
    result_ = DeviceObservation();
    result_.device = device_;
  }
  if (answer->state == GoalState::SUCCEEDED && result_.found)
  {
    state_ = State::SUCCEEDED;
    return;
  }
  // Not found (ABORTED with the nodelet's reason), refused, preempted by the server or lost.
  result_.found = false;
  if (result_.message.empty())
    result_.message = failureText(*answer, "the perception nodelet gave no reason");
  state_ = State::FAILED;
}

DevicePerception::State RosDevicePerception::state() const
{
  settle();
  return state_;
}

const DeviceObservation& RosDevicePerception::result() const
{
  settle();
  return result_;
}

void RosDevicePerception::cancel()
{
  settle();
  if (state_ != State::PENDING)
    return;
  client_.cancel();
  state_ = State::CANCELED;
}

}  // namespace adaptive_bt::nodelets
