# What perception found of one device in one image: adaptive_bt::DeviceObservation as a message.
# header.stamp is the image's exposure (zero: no image was taken); header.frame_id the arm's
# base frame (link00) that pose_base is in.
std_msgs/Header header
bool found
string device
geometry_msgs/Pose pose_base     # the device frame (docs/perception.md) in header.frame_id
float64 handle_angle             # rad, the handle about the device's +z, in [0, handle_symmetry)
float64 handle_symmetry          # rad: pi for a T-bar, 2 pi / N for N spokes; 0: the angle was not measured
float64 quality                  # 0..1: how far to trust it
string camera_frame              # the optical frame the tags' poses are in
adaptive_bt/DetectedTag[] tags    # the device's tags used
string message                   # why not found, or what was doubtful
