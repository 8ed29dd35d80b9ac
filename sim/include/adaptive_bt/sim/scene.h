#pragma once

#include <string>

#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::sim
{
/// Reads a scene YAML: where the base, devices and objects are, their initial states, sensor
/// noise, the seed and scheduled faults. Device and object parameters come from their own
/// YAML files (`file:` relative to the scene file) with per-scene overrides. Throws
/// std::runtime_error naming the file, the key and what was expected.
///
/// \code
///   dt_s: 0.002
///   seed: 7
///   base: {pose: [x, y, z, yaw], params_file: ../robot/base.yaml}
///   arm: {q_initial: [0, 1.5, -1.0, -0.54, 0, 0]}
///   sensors: {effort_noise_nm: 0.02, position_noise_rad: 0.0001, grasp_offset_m: 0.002}
///   camera: {parent: link06, xyz: [0.175, 0, 0.05], width: 848, height: 480, h_fov_deg: 87}   (WristCameraParams)
///   valves:
///     - {file: ../devices/needle_valve.yaml, hub: [0.7, 0, 0.45], axis: [1, 0, 0],
///        rotation_from_closed_rad: 6.0, rotation_known: false, stiffness_scale: 1}
///   estops:
///     - {file: ../devices/estop.yaml, cap: [0.6, 0.2, 0.4], axis_out: [0, 0, 1], latched: false}
///   items:
///     - {file: ../devices/orange.yaml, position: [0.5, -0.2, 0.3], on_support: true}
///   tags:
///     - {id: 3, size_m: 0.04, position: [0.85, 0.06, 0.95], rpy: [0, -1.5708, 0], attached_to: needle_valve}
///   basket: {position: [0.4, -0.35, 0.3], size_m: [0.3, 0.2, 0.12]}
///   obstacles:    # fixed solids the planner avoids (obstacle_spec.h)
///     - {name: wall, shape: box, size_m: [0.05, 1.2, 1.2], position: [0.975, 0, 0.95]}
///   faults:
///     - {type: effort_spike, start_s: 3.0, duration_s: 0.05, joint: 5, magnitude_nm: 40}
///     - {type: base_push, start_s: 5.0, duration_s: 0.5, wrench: [30, 0, 0, 0, 0, 0]}
///     - {type: wrong_detection, start_s: 1.0, duration_s: 2.0}
/// \endcode
SceneConfig loadScene(const std::string& path);
ValveParams loadValveParams(const std::string& path);
EStopParams loadEStopParams(const std::string& path);
GroceryParams loadGroceryParams(const std::string& path);

}  // namespace adaptive_bt::sim
