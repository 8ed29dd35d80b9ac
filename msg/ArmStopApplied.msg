# The hardware nodelet's answer to a direct stop (ArmStop), on `~arm_stops` once the stop has
# taken effect: stopTrajectory() has returned, so no further write() moves the arm along the
# trajectory (docs/sim.md). Sent after the stop, off its path; for tracing and the reaction bench.
uint8 NONE=0      # no motion of an earlier goal was running
uint8 DIRECT=1    # this direct stop stopped the motion
uint8 CANCEL=2    # the arm action's cancel had stopped it already, after the reading arrived
uint8 stopped_by
ArmStop stop                  # the direct stop answered
uint64 stopped_ns             # CLOCK_MONOTONIC (ns) when stopTrajectory() returned (0 for NONE)
