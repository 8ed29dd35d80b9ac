<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- Tighten the needle valve from an unknown tightness with two head-on wrist strategies:
       "fast" turns quickly but its wrist limit leaves no room for the seat; "strong" turns
       slowly with a higher limit. The selector starts fast (nominally quicker) and switches
       when the recorded wrist effort shows fast is no longer safe near the current state.
       "Tight" is an effort signature during the strong strategy, as in the paper (found
       empirically: 3.25 N·m on joint6 at 0.15 rad/s is the seat at about 95 % of its
       seating torque plus the arm's own friction and damping).
       The first attempt grasps: perception finds the valve and its T-bar's angle from the
       wrist camera, the planner plans the approach and the straight grasp, the gripper closes
       with the bar between its jaws (device="needle_valve"). When the wrist runs out of range
       the strategy regrasps (opens, winds back by half a turn at 0.6 rad/s, which its effort
       limit allows, closes), as the paper's robot does.
       Needs JointStateSource, DeviceStateSource, ArmMotion, GripperControl, DevicePerception
       and MotionPlanner: in lockstep (build/bin/sim_demo) or under ROS
       (launch/needle_valve_tighten.launch, `make run`).
       The joint state counts as stale after 0.25 s, for the robot under ROS: there the reading
       travels through the executor's callback queue, seen 0.15 s behind at twice real time on
       two shared cores (needle_valve_tighten_setup.xml says more). In lockstep every reading
       is fresh, so the bound does not change the run. -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="tighten" max_attempts="5" state_window="-0.1;0.1" state_bin_width="0.02">
      <Selector name="selector" type="adaptive_bt/CostMinimizingSelector"/>
      <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="tighten"
                 default_rotation_rad="12.6"/>
      <Strategy name="fast" type="adaptive_bt/JointTwistStrategy" device="needle_valve" joint="joint6" direction="-1"
                speed_rad_s="0.6" twist_rad="0.5" joints="joint6" effort_limits_nm="2.3"
                nominal_attempt_duration_s="1.0" nominal_progress_per_attempt="0.5" nominal_overhead_s="0.2"/>
      <Strategy name="strong" type="adaptive_bt/JointTwistStrategy" device="needle_valve" joint="joint6" direction="-1"
                speed_rad_s="0.15" wind_speed_rad_s="0.6" twist_rad="0.5" joints="joint6" effort_limits_nm="4.0"
                nominal_attempt_duration_s="3.5" nominal_progress_per_attempt="0.5" nominal_overhead_s="0.2"/>
      <TaskCondition name="valve_tight" type="adaptive_bt/EffortSignatureCondition" joint="joint6"
                     threshold_nm="3.25" samples="5" strategies="strong"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
    </AdaptiveTask>
  </BehaviorTree>
</root>
