#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace adaptive_bt
{
/// One AprilTag seen in an image.
struct TagObservation
{
  int id = -1;
  /// The tag's frame (x right, y down as drawn, z into the tag) in the camera's optical frame
  /// (z forward, x right, y down), in metres.
  Eigen::Isometry3d pose_camera = Eigen::Isometry3d::Identity();
  double decision_margin = 0.0;  ///< the detector's confidence (larger is better)
  int hamming = 0;               ///< corrected bit errors
  double pose_error = 0.0;       ///< the pose estimator's object-space error
};

/// What perception found of one device in one image.
///
/// The device frame: origin at the handle's hub (a valve) or the centre of the head's top
/// (an e-stop); +z along the device axis (a valve closes by a right-handed turn about +z; an
/// e-stop's +z points out of the button, pressing moves along −z); +x the handle's direction at
/// angle 0, as the device's tag marks it.
struct DeviceObservation
{
  double stamp_s = -1.0;  ///< time of the image, on the host's clock; < 0: nothing yet
  bool found = false;
  std::string device;
  /// The device frame in the arm's base frame (link00), where plans are made.
  Eigen::Isometry3d pose_base = Eigen::Isometry3d::Identity();
  /// The handle's rotation about +z from +x, in [0, handle_symmetry_rad): an image cannot
  /// tell a T-bar from itself turned by half a turn, so the angle is known only modulo the
  /// handle's symmetry. The unwrapped rotation of a grasped valve comes from the wrist.
  double handle_angle_rad = 0.0;
  /// The handle's symmetry: π for a T-bar, 2π/N for a wheel of N spokes, 0 when the angle
  /// was not measured (no handle, or the handle was not in view).
  double handle_symmetry_rad = 0.0;
  /// 0–1: how far to trust it (the best tag's decision margin against a full-confidence margin,
  /// times the angle match's score when an angle was measured). A consumer decides its threshold.
  double quality = 0.0;
  std::vector<TagObservation> tags;  ///< the device's tags used
  std::string message;               ///< why not found, or what was doubtful
};

/// Perception on request: a strategy's setup asks for one device, then polls until the answer
/// is there (perception does not run on every frame). In lockstep the image is rendered from the
/// simulated wrist camera and detected in-process; under ROS the perception nodelet is asked.
/// Scene faults act on it: a perception dropout makes requests fail; a wrong detection reports
/// a tag with a wrong pose or id.
///
/// Threading: tick thread; no method blocks.
class DevicePerception
{
public:
  enum class State
  {
    IDLE,       ///< nothing requested yet
    PENDING,    ///< the image is being taken or processed
    SUCCEEDED,  ///< result() holds the device (found == true)
    FAILED,     ///< result().message says why (not in view, dropout, unknown device...)
    CANCELED,
  };

  virtual ~DevicePerception() = default;
  /// Starts perceiving `device` from the camera's view now. "" when started, else why not
  /// (e.g. an unknown device, naming the known ones). A new request replaces a pending one.
  virtual std::string request(const std::string& device) = 0;
  virtual State state() const = 0;
  /// The latest completed result (SUCCEEDED or FAILED).
  virtual const DeviceObservation& result() const = 0;
  virtual void cancel() = 0;
};

/// DevicePerception::request()'s refusal of a device the scene's camera does not know, naming
/// the known ones ("a, b and c"): the same words in lockstep and under ROS.
inline std::string unknownDeviceMessage(const std::string& device, const std::vector<std::string>& known_devices)
{
  std::string known;
  for (size_t i = 0; i < known_devices.size(); ++i)
    known += (i == 0 ? "" : i + 1 == known_devices.size() ? " and " : ", ") + known_devices[i];
  return "unknown device '" + device + "'; the scene's camera can perceive " + (known.empty() ? "none" : known);
}

inline const char* toStr(DevicePerception::State state)
{
  switch (state)
  {
    case DevicePerception::State::IDLE:
      return "idle";
    case DevicePerception::State::PENDING:
      return "pending";
    case DevicePerception::State::SUCCEEDED:
      return "succeeded";
    case DevicePerception::State::FAILED:
      return "failed";
    case DevicePerception::State::CANCELED:
      return "canceled";
  }
  return "?";
}

}  // namespace adaptive_bt
