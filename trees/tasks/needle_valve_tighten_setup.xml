<root BTCPP_format="4" main_tree_to_execute="Tighten">
  <!-- The needle valve tightened from an unknown tightness with the two head-on wrist strategies
       of needle_valve_tighten_wrist.xml, with the approach in the task's Setup, made of the
       generic robot actions (adaptive_bt/RobotActionsLibrary), so it runs under the ROS
       executor as in lockstep. Until strategies approach devices by themselves (perception and
       planning), the grasp configuration comes as a goal parameter:
         grasp_q="q1;q2;q3;q4;q5;q6"    joint positions (rad) holding the hub head-on
       The Setup is skipped while the hub is held (after a strategy switch the arm keeps it).
       Needs JointStateSource, DeviceStateSource, ArmMotion and GripperControl.
       The joint state counts as stale after 0.25 s (the lockstep demo: 0.05 s). Under ROS the
       reading travels through the executor's callback queue, and on a loaded machine (two
       cores shared by several builds) that queue was seen 0.15 s behind at twice real time: a
       stale reading then ends the attempt, and as the next attempts start in the same
       starved ticks they end too, using up max_attempts within milliseconds. The check is the
       backstop for a sensor that stopped; the hardware enforces the hard limits itself. -->
  <BehaviorTree ID="Tighten">
    <AdaptiveTask name="tighten" max_attempts="5" state_window="-0.1;0.1" state_bin_width="0.02">
      <Selector name="selector" type="adaptive_bt/CostMinimizingSelector"/>
      <Estimator name="rotation" type="adaptive_bt/ValveRotationEstimator" mode="tighten"
                 default_rotation_rad="12.6"/>
      <Strategy name="fast" type="adaptive_bt/JointTwistStrategy" joint="joint6" direction="-1"
                speed_rad_s="0.6" twist_rad="0.5" joints="joint6" effort_limits_nm="2.3"
                nominal_attempt_duration_s="1.0" nominal_progress_per_attempt="0.5" nominal_overhead_s="0.2"/>
      <Strategy name="strong" type="adaptive_bt/JointTwistStrategy" joint="joint6" direction="-1"
                speed_rad_s="0.15" wind_speed_rad_s="0.6" twist_rad="0.5" joints="joint6" effort_limits_nm="4.0"
                nominal_attempt_duration_s="3.5" nominal_progress_per_attempt="0.5" nominal_overhead_s="0.2"/>
      <TaskCondition name="valve_tight" type="adaptive_bt/EffortSignatureCondition" joint="joint6"
                     threshold_nm="3.25" samples="5" strategies="strong"/>
      <StrategyCondition name="effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
      <Setup><SubTree ID="GraspHub" grasp_q="{grasp_q}"/></Setup>
      <!-- Hold still on the hub: the next attempt's strategy takes over from here. -->
      <Recovery><adaptive_bt.StopArm/></Recovery>
    </AdaptiveTask>
  </BehaviorTree>

  <!-- The same task, but a cancel (or a failed attempt) lets go of the hub and moves the arm
       away to a second goal parameter:
         retract_q="q1;q2;q3;q4;q5;q6"  joint positions (rad) clear of the valve -->
  <BehaviorTree ID="TightenThenRelease">
    <AdaptiveTask name="tighten_release" max_attempts="5" state_window="-0.1;0.1" state_bin_width="0.02">
      <Selector name="selector"/>
      <Estimator name="rotation"/>
      <Strategy name="fast"/>
      <Strategy name="strong"/>
      <TaskCondition name="valve_tight"/>
      <StrategyCondition name="effort_limit"/>
      <Setup><SubTree ID="GraspHub" grasp_q="{grasp_q}"/></Setup>
      <Recovery>
        <Sequence>
          <adaptive_bt.StopArm/>
          <adaptive_bt.OpenGripper/>
          <adaptive_bt.MoveArmToJoints positions="{retract_q}" duration_s="2.0"/>
        </Sequence>
      </Recovery>
    </AdaptiveTask>
  </BehaviorTree>

  <!-- Approach and grasp the hub head-on, unless it is held already. -->
  <BehaviorTree ID="GraspHub">
    <Fallback>
      <adaptive_bt.IsGrasping/>
      <Sequence>
        <adaptive_bt.OpenGripper/>
        <adaptive_bt.MoveArmToJoints positions="{grasp_q}" duration_s="3.0"/>
        <adaptive_bt.CloseGripper max_effort_nm="10"/>
      </Sequence>
    </Fallback>
  </BehaviorTree>
</root>
