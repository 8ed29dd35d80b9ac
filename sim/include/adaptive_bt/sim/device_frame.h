#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "adaptive_bt/sim/simulator.h"

namespace adaptive_bt::sim
{
/// A device's frame in the world, as perception reports it (DeviceObservation): origin at
/// `origin` (a valve's hub, an e-stop's head), +z along `axis`, +x the handle's direction at
/// angle 0 — the x axis of the device's first tag projected onto the handle's plane (world up,
/// then world x, when there is no tag or it is parallel to the axis).
Eigen::Isometry3d deviceFrameWorld(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                                   const std::vector<AprilTagSpec>& tags);

/// The tags of the scene attached to `device`, in scene order.
std::vector<AprilTagSpec> tagsAttachedTo(const SceneConfig& scene, const std::string& device);

/// The world direction of a valve's handle (its T-bar, or a wheel's first spoke) at `angle_rad`
/// (Valve::angle(), 0 = fully open) about the device frame's +z.
Eigen::Vector3d handleDirectionWorld(const Eigen::Isometry3d& world_T_device, double angle_rad);

}  // namespace adaptive_bt::sim
