# The hardware nodelet's fault latch, published latched on `~fault` (`/hardware/fault` for a
# nodelet named `hardware`) once at start-up and on every change. While `active`, every new
# goal is rejected with `message`; the `~reset` service (std_srvs/Trigger) clears the latch.
bool active              # a fault is latched
string call              # the Hardware method that threw, e.g. "write()"; empty when clear
string message           # what went wrong and what the nodelet did about it; empty when clear
time stamp               # ROS time the fault was latched (or cleared)
bool commands_halted     # write() is no longer called: write() or stopTrajectory() itself threw,
                         # so the nodelet cannot make the backend hold the arm (see docs/sim.md)
