# The hardware nodelet's answer to a direct stop (ArmStop), on `~arm_stops` once the stop has
# taken effect: stopTrajectory() has returned, so no further write() moves the arm along the
# trajectory (docs/sim.md). Sent after the stop, off its path; for tracing and the reaction bench.
uint8 NONE=0      # no motion of an earlier goal was running
uint8 DIRECT=1    # this direct stop stopped the motion
uint8 CANCEL=2    # the arm action's cancel had stopped it already, after the reading arrived
uint8 stopped_by
ArmStop stop                  # the direct stop answered
uint64 received_ns            # CLOCK_MONOTONIC (ns) when the stop's callback began in the hardware nodelet
uint64 locked_ns              # CLOCK_MONOTONIC (ns) when that callback had the hardware's lock (after any step in progress)
uint64 stopped_ns             # CLOCK_MONOTONIC (ns) when stopTrajectory() returned (0 for NONE)
