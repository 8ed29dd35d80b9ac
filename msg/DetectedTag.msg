# One AprilTag (tag36h11) seen in an image: adaptive_bt::TagObservation as a message.
int32 id
geometry_msgs/Pose pose_camera   # the tag's frame (x right, y down as drawn, z into the tag) in the
                                 # image's optical frame (z forward, x right, y down), m
float64 decision_margin          # the detector's confidence (larger is better)
int32 hamming                    # bit errors corrected
float64 pose_error               # the pose estimator's object-space error
