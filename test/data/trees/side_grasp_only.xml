<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- The needle valve's high-torque strategy alone, for test/unit/side_grasp_twist_test.cpp: the
       task condition never fires (no joint reaches 100 N·m), so the test watches the simulator. -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="turn" max_attempts="5" state_window="-0.1;0.1" state_bin_width="0.02">
      <Selector name="selector" type="adaptive_bt/FixedOrderSelector"/>
      <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="tighten" default_rotation_rad="12.6"/>
      <Strategy name="high_torque" type="adaptive_bt/SideGraspTwistStrategy" device="needle_valve" direction="1"
                twist_speed_rad_s="0.12" twist_rad="1.5" view_distance_m="0.25" approach_offset_m="0.04"
                joints="joint1;joint2;joint3;joint4;joint5;joint6" effort_limits_nm="15;30;15;15;15;15"/>
      <TaskCondition name="never" type="adaptive_bt/EffortSignatureCondition" joint="joint1" threshold_nm="100" samples="5"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition"/>
    </AdaptiveTask>
  </BehaviorTree>
</root>
