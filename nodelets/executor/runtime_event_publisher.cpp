#include "runtime_event_publisher.h"

#include "adaptive_bt/RuntimeEvent.h"

namespace adaptive_bt::nodelets
{
void RuntimeEventPublisher::advertise(ros::NodeHandle& node_handle, const std::string& topic, uint32_t queue_size)
{
  publisher_ = node_handle.advertise<adaptive_bt::RuntimeEvent>(topic, queue_size);
}

void RuntimeEventPublisher::publish(const Fields& f) const
{
  adaptive_bt::RuntimeEventPtr msg(new adaptive_bt::RuntimeEvent);
  msg->stamp = ros::Time::now();
  msg->goal_id = f.goal_id;
  msg->type = f.type;
  msg->task = f.task;
  msg->time_s = f.time_s;
  msg->attempt = f.attempt;
  msg->counted_attempts = f.counted_attempts;
  msg->strategy = f.strategy;
  msg->parameter = f.parameter;
  msg->outcome = f.outcome;
  msg->ended_by = f.ended_by;
  msg->reason = f.reason;
  msg->plugin = f.plugin;
  msg->success = f.success;
  msg->json = f.json;
  publisher_.publish(msg);
}

}  // namespace adaptive_bt::nodelets
