#pragma once

#include <ros/node_handle.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace adaptive_bt::nodelets
{
/// The hardware nodelet's private parameters (docs/sim.md, "The hardware nodelet"), read and
/// checked before anything starts.
struct HardwareParameters
{
  std::string hardware = "adaptive_bt/SimHardware";  ///< the Hardware plugin's lookup name
  std::optional<std::string> scene;                  ///< SimHardware's scene YAML
  std::optional<int> seed;                           ///< SimHardware: overrides the scene's seed
  double real_time_factor = 1.0;                     ///< simulated seconds per wall second
  double tf_rate_hz = 100.0;                         ///< at most 100
  double heartbeat_timeout_s = 0.5;
  bool require_heartbeat = true;
  int arm_thread_priority = 0;  ///< 0: default scheduling; 1-99: SCHED_FIFO
  /// ~driver/NAME: the backend's own parameters (a driver's address, gains ...), handed to
  /// Hardware::initialize() beside scene and seed, as text; the backend refuses the ones it
  /// does not read.
  std::map<std::string, std::string> driver;
};

/// The names of the parameters HardwareParameters holds, in its order.
const std::vector<std::string>& knownHardwareParameters();

/// Reads the private parameters of `private_handle`. Throws std::runtime_error with one message
/// naming the first wrong parameter, its value and what was expected ("parameter ~tf_rate_hz
/// is 150; expected a rate above 0 and at most 100 Hz"), or, for a parameter in the private
/// namespace that the nodelet does not know (a misspelling, which would otherwise be ignored
/// for the default), its name and the closest known one.
HardwareParameters readHardwareParameters(const ros::NodeHandle& private_handle);

}  // namespace adaptive_bt::nodelets
