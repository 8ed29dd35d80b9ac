// The perception nodelet: perceives a device of the scene in the wrist camera's next image, on
// request (actionlib, adaptive_bt/PerceiveDevice), with the ROS-free classes of perception/
// (sim::ScenePerceiver over perception::DevicePerceiver).
//
// Parameters (private):
//   scene: PATH             the scene YAML the hardware nodelet runs (its devices, their tags and
//                           handles, its seed and its perception faults)
//   seed: N                 overrides the scene's seed (as the hardware nodelet's `seed` does)
//   base_frame: link00      the arm's base frame, where device poses are given
//   image_timeout_s: 2.0    ROS time to wait for the requested image
// Interfaces (in the nodelet's namespace):
//   perceive_device         adaptive_bt/PerceiveDevice action; `perceive_device/devices`
//                           (parameter) lists the devices it knows
//   camera/capture          std_srvs/Trigger, the hardware nodelet's: called for each goal
//   camera/image_raw        sensor_msgs/Image (mono8), taken as ConstPtr: zero-copy in the manager
//   camera/camera_info      sensor_msgs/CameraInfo, the image's intrinsics
//   perceived_devices       adaptive_bt/PerceivedDevice, every answer, published as a Ptr
//   tf                      `tag_<id>` in the image's optical frame, for every tag used
//
// Threading: subscription callbacks (manager threads) only store the latest image and
// camera_info under `mutex_` and wake the worker. The work of a goal — the capture request,
// waiting for the image, the transform, detection (milliseconds) — runs on the action server's
// own thread (SimpleActionServer's execute callback), so nothing blocks a manager thread. Only
// that thread touches the perceiver.
#include <actionlib/server/simple_action_server.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>

#include "adaptive_bt/PerceiveDeviceAction.h"
#include "adaptive_bt/PerceivedDevice.h"
#include "adaptive_bt/nodelets/ros_conversions.h"
#include "adaptive_bt/sim/scene.h"
#include "adaptive_bt/sim/simulator.h"
#include "adaptive_bt/sim_camera/camera_scene.h"
#include "adaptive_bt/sim_camera/scene_perceiver.h"
#include "camera_messages.h"

namespace adaptive_bt::nodelets
{
class PerceptionNodelet : public nodelet::Nodelet
{
public:
  ~PerceptionNodelet() override
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      shutting_down_ = true;
    }
    cv_.notify_all();
    // Joins the execute thread (which returns on shutting_down_) while server_ still points
    // at the server the thread uses.
    if (server_)
      server_->shutdown();
  }

private:
  using Server = actionlib::SimpleActionServer<adaptive_bt::PerceiveDeviceAction>;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string scene_path;
    if (!pnh.getParam("scene", scene_path))
    {
      NODELET_FATAL("perception nodelet: the parameter '%s' (the scene YAML) is missing",
                    pnh.resolveName("scene").c_str());
      return;
    }
    pnh.param<std::string>("base_frame", base_frame_, "link00");
    pnh.param("image_timeout_s", image_timeout_s_, 2.0);
    if (!(image_timeout_s_ > 0.0))
    {
      NODELET_FATAL("perception nodelet: image_timeout_s is %g; it must be positive", image_timeout_s_);
      return;
    }
    try
    {
      sim::SceneConfig scene = sim::loadScene(scene_path);
      int seed = 0;
      seed_ = pnh.getParam("seed", seed) ? uint64_t(seed) : scene.seed;
      devices_ = sim::sceneDevices(scene);
      faults_ = scene.faults;
      // Made now so that a scene perception cannot model (a tag id twice) fails at load; made
      // again should the camera_info's intrinsics differ from the scene's camera.
      intrinsics_ = sim::cameraIntrinsics(scene.camera);
      perceiver_ = std::make_unique<sim::ScenePerceiver>(devices_, intrinsics_, seed_);
      device_names_ = perceiver_->deviceNames();
    }
    catch (const std::exception& ex)
    {
      NODELET_FATAL("perception nodelet: cannot use the scene '%s': %s", scene_path.c_str(), ex.what());
      return;
    }

    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_);
    tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
    image_sub_ = nh.subscribe("camera/image_raw", 2, &PerceptionNodelet::imageCb, this);
    info_sub_ = nh.subscribe("camera/camera_info", 2, &PerceptionNodelet::infoCb, this);
    observation_pub_ = nh.advertise<adaptive_bt::PerceivedDevice>("perceived_devices", 10);
    capture_client_ = nh.serviceClient<std_srvs::Trigger>("camera/capture");
    nh.setParam("perceive_device/devices", device_names_);
    server_ = std::make_unique<Server>(
        nh, "perceive_device", [this](const adaptive_bt::PerceiveDeviceGoalConstPtr& goal) { executeCb(goal); }, false);
    server_->start();
    NODELET_INFO("perception nodelet: %zu devices of '%s' on request (%s)", device_names_.size(), scene_path.c_str(),
                 nh.resolveName("perceive_device").c_str());
  }

  void imageCb(const sensor_msgs::ImageConstPtr& image)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      image_ = image;
    }
    cv_.notify_all();
  }

  void infoCb(const sensor_msgs::CameraInfoConstPtr& info)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    info_ = info;
  }

  //------------------------------------------------------------------- the worker's goal
  void executeCb(const adaptive_bt::PerceiveDeviceGoalConstPtr& goal)
  {
    DeviceObservation obs;
    obs.device = goal->device;
    std::string camera_frame;
    const ros::WallTime started = ros::WallTime::now();
    const bool answered = perceive(goal->device, obs, camera_frame);
    const double took_s = (ros::WallTime::now() - started).toSec();
    // A goal answers within a frame and some milliseconds of work; a slow one is worth a line.
    if (took_s > 0.5)
      NODELET_WARN("perception nodelet: perceiving '%s' took %.3f s of wall time (%s)", goal->device.c_str(), took_s,
                   answered ? (obs.found ? "found" : obs.message.c_str()) : "preempted");
    if (!answered)
    {
      server_->setPreempted(adaptive_bt::PerceiveDeviceResult(), "preempted");
      return;
    }
    adaptive_bt::PerceiveDeviceResult result;
    result.observation = toMsg(obs, base_frame_, camera_frame);
    // Published as a shared pointer and never touched again: zero-copy inside the manager.
    adaptive_bt::PerceivedDevicePtr published(new adaptive_bt::PerceivedDevice(result.observation));
    observation_pub_.publish(published);
    if (obs.found)
      server_->setSucceeded(result, "");
    else
      server_->setAborted(result, obs.message);
  }

  /// Perceives `device` in the next image into `obs` (found, or why not in obs.message). False
  /// when the goal was preempted (or the nodelet is shutting down) on the way.
  bool perceive(const std::string& device, DeviceObservation& obs, std::string& camera_frame)
  {
    if (std::find(device_names_.begin(), device_names_.end(), device) == device_names_.end())
    {
      obs.message = unknownDeviceMessage(device, device_names_);
      return true;
    }
    const ros::Time requested = ros::Time::now();
    std_srvs::Trigger capture;
    if (!capture_client_.waitForExistence(ros::Duration(1.0)) || !capture_client_.call(capture) ||
        !capture.response.success)
    {
      obs.message = "the camera did not take the request: " + capture_client_.getService() +
                    (capture.response.message.empty() ? std::string(" is not there") : ": " + capture.response.message);
      return true;
    }
    // Each blocking step (the capture call, the image, the transform) is bounded; a cancel
    // that came during one is answered right after it.
    if (stopRequested())
      return false;
    feedback("waiting for an image");
    sensor_msgs::ImageConstPtr image;
    sensor_msgs::CameraInfoConstPtr info;
    if (!waitForImage(requested, image, info))
      return false;
    if (!image)
    {
      obs.message = "no image on " + image_sub_.getTopic() + " within " + std::to_string(image_timeout_s_) +
                    " s of the request at " + std::to_string(requested.toSec()) + " s";
      return true;
    }
    camera_frame = image->header.frame_id;
    const double stamp_s = image->header.stamp.toSec();
    obs.stamp_s = stamp_s;
    // The scene's faults act at the exposure, as in lockstep (sim::ScenePerceiver).
    if (sim::faultActiveAt(faults_, sim::Fault::Type::PERCEPTION_DROPOUT, stamp_s))
    {
      obs = sim::ScenePerceiver::dropout(device, stamp_s);
      return true;
    }
    feedback("detecting");
    if (auto why = preparePerceiver(info); !why.empty())
    {
      obs.message = why;
      return true;
    }
    Eigen::Isometry3d base_T_camera;
    try
    {
      base_T_camera = tf2::transformToEigen(
          tf_buffer_->lookupTransform(base_frame_, camera_frame, image->header.stamp, ros::Duration(0.5)));
    }
    catch (const tf2::TransformException& ex)
    {
      obs.message = "no transform from " + base_frame_ + " to the image's frame '" + camera_frame + "' at " +
                    std::to_string(stamp_s) + " s: " + ex.what();
      return true;
    }
    if (stopRequested())
      return false;
    perception::GrayImage gray;
    if (auto why = grayFromImage(image, gray); !why.empty())
    {
      obs.message = why;
      return true;
    }
    obs = perceiver_->perceive(device, gray, base_T_camera,
                               sim::faultActiveAt(faults_, sim::Fault::Type::WRONG_DETECTION, stamp_s));
    broadcastTags(obs, image->header);
    return true;
  }

  bool stopRequested()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return shutting_down_ || !ros::ok() || server_->isPreemptRequested();
  }

  /// Waits for an image exposed at or after `requested`, and its camera_info. False when
  /// preempted or shutting down; true with a null image when none came in time.
  bool waitForImage(const ros::Time& requested, sensor_msgs::ImageConstPtr& image,
                    sensor_msgs::CameraInfoConstPtr& info)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true)
    {
      if (shutting_down_ || !ros::ok() || server_->isPreemptRequested())
        return false;
      if (image_ && image_->header.stamp >= requested && info_ && info_->header.stamp == image_->header.stamp)
      {
        image = image_;
        info = info_;
        return true;
      }
      if ((ros::Time::now() - requested).toSec() > image_timeout_s_)
        return true;
      // Short waits: preemption and ROS time are polled, not signalled.
      cv_.wait_for(lock, std::chrono::milliseconds(10));
    }
  }

  /// The perceiver for these intrinsics (made again when they change). "" or why not.
  std::string preparePerceiver(const sensor_msgs::CameraInfoConstPtr& info)
  {
    perception::CameraIntrinsics k;
    if (auto why = intrinsicsFromCameraInfo(*info, k); !why.empty())
      return why;
    if (k.width != intrinsics_.width || k.height != intrinsics_.height || k.fx != intrinsics_.fx ||
        k.fy != intrinsics_.fy || k.cx != intrinsics_.cx || k.cy != intrinsics_.cy)
    {
      perceiver_ = std::make_unique<sim::ScenePerceiver>(devices_, k, seed_);
      intrinsics_ = k;
    }
    return "";
  }

  void broadcastTags(const DeviceObservation& obs, const std_msgs::Header& image_header)
  {
    std::vector<geometry_msgs::TransformStamped> tags;
    for (const auto& tag : obs.tags)
    {
      geometry_msgs::TransformStamped t = tf2::eigenToTransform(tag.pose_camera);
      t.header = image_header;
      t.child_frame_id = "tag_" + std::to_string(tag.id);
      tags.push_back(t);
    }
    if (!tags.empty())
      tf_broadcaster_->sendTransform(tags);
  }

  void feedback(const std::string& stage)
  {
    adaptive_bt::PerceiveDeviceFeedback f;
    f.stage = stage;
    server_->publishFeedback(f);
  }

  std::string base_frame_;
  double image_timeout_s_ = 2.0;
  uint64_t seed_ = 0;
  std::vector<sim::SceneDevice> devices_;
  std::vector<std::string> device_names_;
  std::vector<sim::Fault> faults_;

  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  ros::Subscriber image_sub_, info_sub_;
  ros::Publisher observation_pub_;
  ros::ServiceClient capture_client_;
  std::unique_ptr<Server> server_;

  std::mutex mutex_;
  std::condition_variable cv_;
  sensor_msgs::ImageConstPtr image_;      // under mutex_: the latest
  sensor_msgs::CameraInfoConstPtr info_;  // under mutex_: the latest
  bool shutting_down_ = false;            // under mutex_

  // The execute thread's alone (after onInit).
  std::unique_ptr<sim::ScenePerceiver> perceiver_;
  perception::CameraIntrinsics intrinsics_;
};

}  // namespace adaptive_bt::nodelets

PLUGINLIB_EXPORT_CLASS(adaptive_bt::nodelets::PerceptionNodelet, nodelet::Nodelet)
