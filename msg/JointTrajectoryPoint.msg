# One waypoint of an arm trajectory (control_msgs is not packaged in Debian).
float64[] positions        # rad, in the order of the goal's joint_names
duration time_from_start
