<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- The paper's baseline for estop_release: estop_release_adaptive.xml with the
       fixed-order selector (a Fallback of its one strategy) in place of the cost-minimizing one,
       so it has the same monitor, recovery and recording.
       Release the latched e-stop (IDEC HW1X-BV411-R) by twisting its head against the reset
       torque, as the paper's "very similar to the low-torque" head-on twist (docs/tasks.md,
       "estop_press and estop_release", has every parameter's source).
       The Setup moves the wrist camera to 0.35 m in front of the head on its axis, unless the
       head is held (a later attempt). "twist" is the head-on wrist twist of the needle valve
       (JointTwistStrategy, HeadOnGraspNode) on a round head (handle="round": the jaws grip it
       at any angle): it perceives the e-stop by its tag, plans the approach to 8 cm in front of
       the head and the straight grasp, closes on the head and turns the wrist roll 1.2 rad at
       0.6 rad/s, past the 60° (1.047 rad) that release the latch. "released" is the latch
       measured by the DeviceStateSource: the held head twisted by the reset angle, from the
       tool's rotation about the button's axis (forward kinematics of the measured joints).
       Safe effort limits: the standard factor 2 (15 N·m, joint2 30 N·m).
       The Exit lets go and takes the arm back to the viewing pose; so does the Recovery.
       Needs JointStateSource, DeviceStateSource, ArmMotion, GripperControl, DevicePerception
       and MotionPlanner: in lockstep with build/bin/sim_demo (task estop_release, baseline). -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="estop_release" max_attempts="3" state_window="0;0" state_bin_width="0.5">
      <Selector name="selector" type="adaptive_bt/FixedOrderSelector" order="twist"/>
      <Estimator name="button" type="adaptive_bt/ButtonStateEstimator" mode="release"/>
      <Strategy name="twist" type="adaptive_bt/JointTwistStrategy" device="estop" handle="round" joint="joint6"
                direction="-1" twist_rad="1.2" speed_rad_s="0.6" joints="joint1;joint2;joint3;joint4;joint5;joint6"
                effort_limits_nm="15;30;15;15;15;15"
                nominal_attempt_duration_s="4" nominal_progress_per_attempt="1" nominal_overhead_s="3"/>
      <TaskCondition name="released" type="adaptive_bt/ButtonStateCondition" state="released"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
      <Setup>
        <Fallback>
          <adaptive_bt.IsGrasping/>
          <SubTree ID="ViewEStop"/>
        </Fallback>
      </Setup>
      <Exit><SubTree ID="LetGoAndView"/></Exit>
      <Recovery>
        <Sequence>
          <adaptive_bt.StopArm/>
          <SubTree ID="LetGoAndView"/>
        </Sequence>
      </Recovery>
    </AdaptiveTask>
  </BehaviorTree>

  <!-- The wrist camera 0.35 m in front of the e-stop's head, looking along its axis. -->
  <BehaviorTree ID="ViewEStop">
    <adaptive_bt.MoveArmToJoints positions="0;0.6250;-0.9397;0.3146;0;0" duration_s="3.0"/>
  </BehaviorTree>

  <BehaviorTree ID="LetGoAndView">
    <Sequence>
      <adaptive_bt.OpenGripper/>
      <SubTree ID="ViewEStop"/>
    </Sequence>
  </BehaviorTree>
</root>
