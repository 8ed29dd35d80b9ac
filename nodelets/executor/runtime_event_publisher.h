#pragma once

#include <ros/node_handle.h>
#include <ros/publisher.h>

#include <string>

namespace adaptive_bt::nodelets
{
/// Publishes the runtime's events as adaptive_bt/RuntimeEvent messages (~events).
///
/// The generated message type adaptive_bt::RuntimeEvent has the name of the runtime's C++
/// struct (adaptive_bt/runtime_event.h), so no file may see both: this class takes the fields
/// as plain values, and only its .cpp includes the message header.
class RuntimeEventPublisher
{
public:
  /// What one message carries (see msg/RuntimeEvent.msg).
  struct Fields
  {
    std::string goal_id;
    std::string type;
    std::string task;
    double time_s = 0.0;
    int attempt = 0;
    int counted_attempts = 0;
    std::string strategy;
    double parameter = 0.0;
    std::string outcome;
    std::string ended_by;
    std::string reason;
    std::string plugin;
    bool success = false;
    std::string json;
  };

  void advertise(ros::NodeHandle& node_handle, const std::string& topic, uint32_t queue_size);
  /// Publishes one message (a shared pointer: zero copy inside a manager), stamped now.
  void publish(const Fields& fields) const;

private:
  ros::Publisher publisher_;
};

}  // namespace adaptive_bt::nodelets
