<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- needle_valve_loosen, the paper's baseline (docs/tasks.md): the same task with the fixed-order
       selector, the faster strategy first, as backward chaining with stacked Fallbacks would try
       them; once low_torque has failed it keeps high_torque for the rest of the trial. Otherwise as
       needle_valve_loosen_adaptive.xml: loosen the seated needle valve by the
       requested angle (target_rotation_rad, 3 rad) with the paper's two strategies.
       - low_torque: grasp the hub head-on and twist with the wrist roll alone, 0.6 rad/s; its wrist
         limit is 3 N·m (the larger safety factor, docs/tasks.md), which the running valve leaves
         room for and the seated valve's unseating torque (2.4 N·m, plus the arm's own friction
         and damping) does not.
       - high_torque: grasp the T-bar's end from the side and turn it round the stem with the whole
         arm, 0.12 rad/s (5 times slower); standard limits.
       The selector starts with the one predicted to finish first; when low_torque's wrist limit
       stops it at the seat, high_torque breaks the valve away, and with the valve loose the
       selector goes back to low_torque (the baseline keeps high_torque). Done when the valve has
       turned open by the requested angle (TaskGoalReachedCondition on the estimator's state).
       Needs JointStateSource, DeviceStateSource, ArmMotion, GripperControl, DevicePerception and
       MotionPlanner: in lockstep (build/bin/sim_demo ‑‑task needle_valve_loosen ‑‑baseline) or under ROS. -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="loosen" max_attempts="5" state_window="-0.1;0.1" state_bin_width="0.02">
      <Selector name="selector" type="adaptive_bt/FixedOrderSelector"/>
      <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="loosen" target_rotation_rad="3"/>
      <Strategy name="low_torque" type="adaptive_bt/JointTwistStrategy" device="needle_valve" joint="joint6"
                direction="1" speed_rad_s="0.6" twist_rad="0.5"
                joints="joint1;joint2;joint3;joint4;joint5;joint6" effort_limits_nm="15;30;15;15;15;3"
                nominal_attempt_duration_s="1.0" nominal_progress_per_attempt="0.5" nominal_overhead_s="0.2"/>
      <Strategy name="high_torque" type="adaptive_bt/SideGraspTwistStrategy" device="needle_valve" direction="-1"
                twist_speed_rad_s="0.12" twist_rad="1.5" view_distance_m="0.25" approach_offset_m="0.04"
                joints="joint1;joint2;joint3;joint4;joint5;joint6" effort_limits_nm="15;30;15;15;15;15"
                nominal_attempt_duration_s="12.5" nominal_progress_per_attempt="1.5" nominal_overhead_s="6"/>
      <TaskCondition name="valve_open" type="adaptive_bt/TaskGoalReachedCondition"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
    </AdaptiveTask>
  </BehaviorTree>
</root>
