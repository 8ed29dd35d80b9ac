#pragma once
// Private to the strategies library: what a strategy's setup makes of a perception request.

#include <string>

#include "adaptive_bt/core/basic_types.h"
#include "adaptive_bt/perception.h"

namespace adaptive_bt::strategies
{
/// Polls `perception`'s request for `device`: RUNNING while the answer is pending; SUCCESS when
/// the device was found with at least `min_quality`; FAILURE otherwise, with `why` saying so.
inline NodeStatus pollPerception(const DevicePerception& perception, const std::string& device, double min_quality,
                                 std::string& why)
{
  switch (perception.state())
  {
    case DevicePerception::State::PENDING:
    case DevicePerception::State::IDLE:
      return NodeStatus::RUNNING;
    case DevicePerception::State::SUCCEEDED:
      break;
    default:
      why = device + " was not found: " + perception.result().message;
      return NodeStatus::FAILURE;
  }
  if (perception.result().quality < min_quality)
  {
    why = device + " was found with quality " + std::to_string(perception.result().quality) + ", below the " +
          std::to_string(min_quality) + " this strategy needs";
    return NodeStatus::FAILURE;
  }
  return NodeStatus::SUCCESS;
}

}  // namespace adaptive_bt::strategies
