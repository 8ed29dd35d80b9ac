#pragma once

#include <sensor_msgs/JointState.h>

#include <chrono>
#include <cstdint>

#include "adaptive_bt/robot_resources.h"

namespace adaptive_bt::nodelets
{
/// JointStateSource from the hardware nodelet's `joint_states`. The executor's subscription
/// hands every message here (update(), on the tick thread); the message is kept as the
/// publisher's shared pointer (zero-copy inside a nodelet manager) and converted lazily, once
/// per new message, on the first latest() after it, like SimJointStateSource caches by stamp.
/// The stamp is the message's header stamp (ROS time: /clock in simulation). update() also
/// notes when the message arrived on the monotonic clock (steady_clock, which is
/// CLOCK_MONOTONIC on Linux and so comparable across processes), for the direct stop's trace.
class RosJointStateSource : public JointStateSource
{
public:
  void update(const sensor_msgs::JointState::ConstPtr& message)
  {
    arrival_ns_ = uint64_t(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
            .count());
    message_ = message;
  }
  const JointStateReading& latest() const override;
  /// The latest message (null before the first).
  const sensor_msgs::JointState::ConstPtr& message() const { return message_; }
  /// CLOCK_MONOTONIC (ns) when the latest message arrived (0 before the first).
  uint64_t arrivalNs() const { return arrival_ns_; }

private:
  uint64_t arrival_ns_ = 0;
  sensor_msgs::JointState::ConstPtr message_;
  // Held, not only compared: a freed message's address could be reused by a newer one.
  mutable sensor_msgs::JointState::ConstPtr converted_;
  mutable JointStateReading cached_;
};

}  // namespace adaptive_bt::nodelets
