#include "adaptive_bt/perception/device_perceiver.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace adaptive_bt::perception
{
namespace
{
/// A decision margin at or above this counts as full confidence (synthetic images decode at
/// about 190, real ones at 50–150 in good light).
constexpr double kFullConfidenceMargin = 100.0;
}  // namespace

namespace
{
AprilTagDetectorOptions withDecimation(AprilTagDetectorOptions o, double quad_decimate)
{
  o.quad_decimate = quad_decimate;
  return o;
}
}  // namespace

DevicePerceiver::DevicePerceiver(std::vector<DeviceModel> devices, const CameraIntrinsics& intrinsics,
                                 const DevicePerceiverOptions& options)
    : devices_(std::move(devices)), intrinsics_(intrinsics), detector_(options.detector)
{
  if (options.fallback_quad_decimate > 0.0)
    fallback_detector_ =
        std::make_unique<AprilTagDetector>(withDecimation(options.detector, options.fallback_quad_decimate));
  std::set<std::string> names;
  for (const auto& d : devices_)
  {
    if (!names.insert(d.name).second)
      throw std::invalid_argument("DevicePerceiver: two devices are named '" + d.name + "'");
    for (const auto& tag : d.tags)
    {
      if (!(tag.size_m > 0.0))
        throw std::invalid_argument("DevicePerceiver: tag " + std::to_string(tag.id) + " of '" + d.name +
                                    "' needs a positive size_m");
      if (!tag_size_m_.emplace(tag.id, tag.size_m).second)
        throw std::invalid_argument("DevicePerceiver: tag " + std::to_string(tag.id) +
                                    " marks two devices or appears twice; each tag id must be unique");
    }
    estimators_.push_back(d.handle.order() > 0 ? std::make_unique<HandleAngleEstimator>(d.handle, options.handle)
                                               : nullptr);
  }
}

const DeviceModel* DevicePerceiver::find(const std::string& device) const
{
  for (const auto& d : devices_)
    if (d.name == device)
      return &d;
  return nullptr;
}

std::string DevicePerceiver::deviceNames() const
{
  std::string out;
  for (size_t i = 0; i < devices_.size(); ++i)
    out += (i == 0 ? "" : i + 1 == devices_.size() ? " and " : ", ") + devices_[i].name;
  return out.empty() ? "none" : out;
}

std::vector<TagObservation> DevicePerceiver::detectTags(const GrayImage& image, const std::string& wanted_device)
{
  const auto size_of = [this](int id)
  {
    auto it = tag_size_m_.find(id);
    return it == tag_size_m_.end() ? 0.0 : it->second;
  };
  std::vector<TagObservation> tags = detector_.detect(image, intrinsics_, size_of);
  const DeviceModel* wanted = wanted_device.empty() ? nullptr : find(wanted_device);
  if (!wanted || !fallback_detector_)
    return tags;
  for (const auto& seen : tags)
    for (const auto& tag : wanted->tags)
      if (seen.id == tag.id)
        return tags;
  return fallback_detector_->detect(image, intrinsics_, size_of);
}

DeviceObservation DevicePerceiver::observe(const std::string& device, const std::vector<TagObservation>& tags,
                                           const GrayImage& image, const Eigen::Isometry3d& base_T_camera) const
{
  DeviceObservation obs;
  obs.device = device;
  obs.stamp_s = image.stamp_s;
  const DeviceModel* model = find(device);
  if (!model)
  {
    obs.message = "unknown device '" + device + "'; perception knows " + deviceNames();
    return obs;
  }
  const size_t index = size_t(model - devices_.data());

  // The device frame from each of its tags, weighted by how surely the tag was decoded.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d quaternion_sum = Eigen::Vector4d::Zero();
  Eigen::Quaterniond reference = Eigen::Quaterniond::Identity();
  double weight_sum = 0.0;
  double best_margin = 0.0;
  for (const auto& seen : tags)
    for (const auto& tag : model->tags)
    {
      if (tag.id != seen.id)
        continue;
      const Eigen::Isometry3d camera_T_device = seen.pose_camera * tag.device_T_tag.inverse();
      const double w = std::max(seen.decision_margin, 1e-3);
      Eigen::Quaterniond q(camera_T_device.linear());
      if (weight_sum == 0.0)
        reference = q;
      else if (reference.dot(q) < 0.0)
        q.coeffs() = -q.coeffs();  // same hemisphere, so the average means something
      position += w * camera_T_device.translation();
      quaternion_sum += w * q.coeffs();
      weight_sum += w;
      best_margin = std::max(best_margin, seen.decision_margin);
      obs.tags.push_back(seen);
    }
  if (weight_sum == 0.0)
  {
    std::string ids, seen_ids;
    for (const auto& tag : model->tags)
      ids += (ids.empty() ? "" : ", ") + std::to_string(tag.id);
    for (const auto& seen : tags)
      seen_ids += (seen_ids.empty() ? "" : ", ") + std::to_string(seen.id);
    obs.message = "none of the tags of '" + device + "' (" + (ids.empty() ? "it has none" : "ids " + ids) +
                  ") is in view" + (seen_ids.empty() ? "; no tag was seen" : "; seen: " + seen_ids);
    return obs;
  }
  Eigen::Isometry3d camera_T_device = Eigen::Isometry3d::Identity();
  camera_T_device.translation() = position / weight_sum;
  Eigen::Quaterniond mean;
  mean.coeffs() = quaternion_sum.normalized();
  camera_T_device.linear() = mean.toRotationMatrix();

  obs.found = true;
  obs.pose_base = base_T_camera * camera_T_device;
  obs.quality = std::min(1.0, best_margin / kFullConfidenceMargin);
  if (const auto& estimator = estimators_[index])
  {
    const HandleAngleMeasurement angle = estimator->estimate(image, intrinsics_, camera_T_device);
    if (angle.measured)
    {
      // The hub where the handle was found: the tag's rotation is less sure than the match.
      camera_T_device.translation() +=
          camera_T_device.linear() * Eigen::Vector3d(angle.hub_offset_m.x(), angle.hub_offset_m.y(), 0.0);
      obs.pose_base = base_T_camera * camera_T_device;
      obs.handle_angle_rad = angle.angle_rad;
      obs.handle_symmetry_rad = angle.symmetry_rad;
      obs.quality *= std::clamp(angle.score, 0.0, 1.0);
    }
    else
      obs.message = "handle angle not measured: " + angle.message;
  }
  return obs;
}

}  // namespace adaptive_bt::perception
