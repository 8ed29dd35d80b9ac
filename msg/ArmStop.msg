# The executor's direct stop of the arm's motion (docs/executor.md, "The stop path"), published
# on `arm/stop` beside the arm action's cancel, in the tick that cancels the motion. The hardware
# nodelet stops the motion of an arm goal sent before `header.stamp` (a goal sent at or after it
# is left alone: over TCPROS the stop and a newer goal may arrive in either order).
Header header                 # stamp: ROS time when the executor issued the stop
time reading_stamp            # the header stamp of the latest joint state the executor had
uint64 reading_arrival_ns     # CLOCK_MONOTONIC (ns) when that joint state reached the executor
uint64 published_ns           # CLOCK_MONOTONIC (ns) just before the executor published this stop
