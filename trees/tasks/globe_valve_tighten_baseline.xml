<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- globe_valve_tighten, the paper's baseline (one strategy: the fixed-order selector has nothing to order) (docs/tasks.md): tighten the DN40 globe valve from an unknown
       tightness with the paper's one strategy, a rim grasp: the handwheel held at its rim from the
       side, the approach tilted 30 degrees towards the hub, and turned round the stem with the
       whole arm. "Tight" is the seat's effort signature (ValveSeatedCondition).
       In lockstep: build/bin/sim_demo ‑‑task globe_valve_tighten ‑‑baseline. -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="tighten" max_attempts="5" state_window="-0.1;0.1" state_bin_width="0.02">
      <Selector name="selector" type="adaptive_bt/FixedOrderSelector"/>
      <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="tighten" default_rotation_rad="20.7"/>
      <Strategy name="rim" type="adaptive_bt/SideGraspTwistStrategy" device="globe_valve" direction="1"
                rim_candidates="6" grasp_radius_m="0.089" tilt_rad="0.52" twist_speed_rad_s="0.12" twist_rad="1.5"
                view_distance_m="0.25" approach_offset_m="0.04"
                joints="joint1;joint2;joint3;joint4;joint5;joint6" effort_limits_nm="15;30;15;15;15;15"
                nominal_attempt_duration_s="12.5" nominal_progress_per_attempt="1.5" nominal_overhead_s="6"/>
      <TaskCondition name="valve_tight" type="adaptive_bt/ValveSeatedCondition"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
    </AdaptiveTask>
  </BehaviorTree>
</root>
