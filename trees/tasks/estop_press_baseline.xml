<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- The paper's baseline for estop_press: estop_press_adaptive.xml with the fixed-order
       selector (a Fallback of its one strategy) in place of the cost-minimizing one, so it has
       the same monitor, recovery and recording.
       Press the e-stop (IDEC HW1X-BV411-R) until it latches: the paper's "manipulate device"
       (Fig. 5) with one strategy, approach, push, retract (docs/tasks.md, "estop_press and
       estop_release", has every parameter's source).
       The Setup moves the wrist camera to 0.35 m in front of the head on its axis (inverse
       kinematics of that camera pose for config/scenes/estop_press.yaml), where perception
       finds the e-stop by its tag. "push" closes the jaws into a pusher, perceives the button,
       plans the approach to 2 cm in front of its head, pushes along the axis at 10 mm/s until the
       measured stroke is 7.75 mm (midway between the 5.5 mm latch and the 10 mm end stop), at
       most 25 mm as planned (the base gives way under the push), and retracts. "pressed" is the
       latch measured by the DeviceStateSource from the tool's position along the button's axis.
       Safe effort limits: the standard factor 2 (15 N·m, joint2 30 N·m).
       The Exit and the Recovery take the arm back to the viewing pose, clear of the panel.
       Needs JointStateSource, DeviceStateSource, ArmMotion, GripperControl, DevicePerception
       and MotionPlanner: in lockstep with build/bin/sim_demo (task estop_press, baseline). -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="estop_press" max_attempts="3" state_window="0;0" state_bin_width="0.5">
      <Selector name="selector" type="adaptive_bt/FixedOrderSelector" order="push"/>
      <Estimator name="button" type="adaptive_bt/ButtonStateEstimator" mode="press"/>
      <Strategy name="push" type="adaptive_bt/ButtonPressStrategy" device="estop" press_stroke_m="0.00775"
                max_push_m="0.025" push_speed_m_s="0.01" retract_speed_m_s="0.05" approach_offset_m="0.02"
                approach_speed_factor="0.2" joints="joint1;joint2;joint3;joint4;joint5;joint6"
                effort_limits_nm="15;30;15;15;15;15"
                nominal_attempt_duration_s="6" nominal_progress_per_attempt="1" nominal_overhead_s="3"/>
      <TaskCondition name="pressed" type="adaptive_bt/ButtonStateCondition" state="pressed"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
      <Setup><SubTree ID="ViewEStop"/></Setup>
      <Exit><SubTree ID="ViewEStop"/></Exit>
      <Recovery>
        <Sequence>
          <adaptive_bt.StopArm/>
          <SubTree ID="ViewEStop"/>
        </Sequence>
      </Recovery>
    </AdaptiveTask>
  </BehaviorTree>

  <!-- The wrist camera 0.35 m in front of the e-stop's head, looking along its axis. -->
  <BehaviorTree ID="ViewEStop">
    <adaptive_bt.MoveArmToJoints positions="0;0.6250;-0.9397;0.3146;0;0" duration_s="3.0"/>
  </BehaviorTree>
</root>
