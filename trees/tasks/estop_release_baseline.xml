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

  <TreeNodesModel>
    <Control ID="AdaptiveTask">
      <input_port name="max_attempts" type="int" default="5">counted attempts allowed</input_port>
      <input_port name="max_total_attempts" type="int">all attempts, counted or not (a guard against endless regrasps); default 20 × max_attempts</input_port>
      <input_port name="state_window" type="std::string" default="0;0">s_L;s_U: the selector's window s_L &lt;= s' - s &lt;= s_U, in task-state units</input_port>
      <input_port name="state_bin_width" type="double" default="0.05">resolution of the recorded effort summaries, in task-state units</input_port>
      <input_port name="sensor_timeout_s" type="double" default="2">how long the next attempt waits after a sensor fault before the task fails (s)</input_port>
      <input_port name="selector" type="std::string">name of a selector made earlier, instead of a &lt;Selector&gt; child</input_port>
      <input_port name="estimator" type="std::string">name of an estimator made earlier, instead of an &lt;Estimator&gt; child</input_port>
    </Control>
    <Action ID="Estimator">
      <input_port name="type" type="std::string">lookup name of the estimator's class (e.g. adaptive_bt/ValveRotationEstimator); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="mode" type="std::string">adaptive_bt/ButtonStateEstimator: press (done when latched) or release (done when released) (default press) | adaptive_bt/ValveRotationEstimator: tighten (state: rotation left to closed) or loosen (state: rotation turned open) (default tighten)</input_port>
      <input_port name="pre_snapshot" type="std::string">adaptive_bt/ObjectWeightEstimator: name of the effort snapshot taken before lifting (default pre_lift)</input_port>
      <input_port name="post_snapshot" type="std::string">adaptive_bt/ObjectWeightEstimator: name of the effort snapshot taken after lifting (default post_lift)</input_port>
      <input_port name="default_rotation_rad" type="double">adaptive_bt/ValveRotationEstimator: tighten: the state (rotation left to closed) while the required rotation is unknown (rad, positive) (default 12.6)</input_port>
      <input_port name="target_rotation_rad" type="double">adaptive_bt/ValveRotationEstimator: loosen: the requested angle open, the goal (rad, positive) (default 3.14)</input_port>
    </Action>
    <Decorator ID="Exit">runs when the strategy's part of an attempt succeeded, before the task-done check</Decorator>
    <Decorator ID="Recovery">runs after a failed attempt (and after a stop)</Decorator>
    <Action ID="Selector">
      <input_port name="type" type="std::string">lookup name of the selector's class (e.g. adaptive_bt/CostMinimizingSelector); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="speed_alphas" type="std::vector&lt;double&gt;">adaptive_bt/CostMinimizingSelector: α_i &gt;= 0, in the order of the estimator's effort changes: a continuous strategy gets a = clamp(max(a_L, 1 − Σ α_i |ΔT_i|)) (the appendix's a_H(s)); empty: a = 1 clamped to its range</input_port>
      <input_port name="order" type="std::vector&lt;std::string&gt;">adaptive_bt/FixedOrderSelector: strategy names in the order they are tried, e.g. &quot;low_torque;high_torque&quot;; empty: the order of the &lt;Strategy&gt; elements</input_port>
    </Action>
    <Decorator ID="Setup">runs at the start of each attempt, before the strategy is selected</Decorator>
    <Action ID="Strategy">
      <input_port name="type" type="std::string">lookup name of the strategy's class (e.g. adaptive_bt/JointTwistStrategy); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="joints" type="std::vector&lt;std::string&gt;">joints with a safe effort limit, e.g. &quot;joint2;joint6&quot; [every strategy]</input_port>
      <input_port name="effort_limits_nm" type="std::vector&lt;double&gt;">safe effort limit of each of 'joints' (N·m), positive [every strategy]</input_port>
      <input_port name="nominal_attempt_duration_s" type="double">the selector's duration of one attempt before any is recorded (s) (default 10) [every strategy]</input_port>
      <input_port name="nominal_progress_per_attempt" type="double">the selector's task-state change of one attempt before any is recorded (default 1) [every strategy]</input_port>
      <input_port name="nominal_overhead_s" type="double">approach, grasp and retract: what a switch to this strategy costs (s) (default 5) [every strategy]</input_port>
      <input_port name="parameter_name" type="std::string">name of the parameter the selector chooses (default speed_factor) [every strategy]</input_port>
      <input_port name="parameter_min" type="double">lower end of a continuous parameter (&gt; 0); absent: the parameter is fixed [every strategy]</input_port>
      <input_port name="parameter_max" type="double">upper end of a continuous parameter (&gt;= parameter_min) (default 1) [every strategy]</input_port>
      <input_port name="device" type="std::string">adaptive_bt/ButtonPressStrategy: the button to perceive and press, e.g. estop (required) | adaptive_bt/JointTwistStrategy: device to perceive and grasp (e.g. needle_valve); empty: no approach, the handle is held already</input_port>
      <input_port name="press_stroke_m" type="double">adaptive_bt/ButtonPressStrategy: the measured stroke that ends the push: past the latch, short of the end stop (m, positive) (default 0.00775)</input_port>
      <input_port name="max_push_m" type="double">adaptive_bt/ButtonPressStrategy: how deep the push is planned below the perceived head (m, at least press_stroke_m) (default 0.00875)</input_port>
      <input_port name="push_speed_m_s" type="double">adaptive_bt/ButtonPressStrategy: tool speed along the axis while pushing (m/s, positive) (default 0.01)</input_port>
      <input_port name="retract_speed_m_s" type="double">adaptive_bt/ButtonPressStrategy: tool speed back out to the pre-press pose (m/s, positive) (default 0.05)</input_port>
      <input_port name="approach_offset_m" type="double">adaptive_bt/ButtonPressStrategy: distance in front of the head where the approach ends (m, positive) (default 0.02) | adaptive_bt/JointTwistStrategy: distance in front of the handle where the approach ends (m, positive) (default 0.08)</input_port>
      <input_port name="approach_speed_factor" type="double">adaptive_bt/ButtonPressStrategy: speed factor of the planned approach (0, 1] (default 0.2) | adaptive_bt/JointTwistStrategy: speed factor of the planned approach (0, 1] (default 0.2)</input_port>
      <input_port name="min_perception_quality" type="double">adaptive_bt/ButtonPressStrategy: lowest perception quality accepted [0, 1] (default 0.2) | adaptive_bt/JointTwistStrategy: lowest perception quality accepted [0, 1] (default 0.2)</input_port>
      <input_port name="grip_effort_nm" type="double">adaptive_bt/ButtonPressStrategy: gripper effort closing the jaws into a pusher (N·m, positive) (default 5) | adaptive_bt/JointTwistStrategy: gripper effort closing on the handle (N·m, positive) (default 10)</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/JointTwistStrategy: the arm joint that twists, e.g. joint6 (required)</input_port>
      <input_port name="direction" type="double">adaptive_bt/JointTwistStrategy: +1 or -1: the joint's direction of turning (default 1)</input_port>
      <input_port name="twist_rad" type="double">adaptive_bt/JointTwistStrategy: angle turned per attempt (rad, positive) (default 0.5)</input_port>
      <input_port name="speed_rad_s" type="double">adaptive_bt/JointTwistStrategy: joint speed while twisting (rad/s, positive) (default 0.5)</input_port>
      <input_port name="wind_speed_rad_s" type="double">adaptive_bt/JointTwistStrategy: joint speed winding back during a regrasp (rad/s); default: speed_rad_s</input_port>
      <input_port name="limit_margin_rad" type="double">adaptive_bt/JointTwistStrategy: distance kept from the joint's range limit; a regrasp comes first (rad, &gt;= 0) (default 0.1)</input_port>
      <input_port name="grasp_speed_m_s" type="double">adaptive_bt/JointTwistStrategy: speed of the straight grasp motion (m/s, positive) (default 0.03)</input_port>
      <input_port name="handle_symmetry_rad" type="double">adaptive_bt/JointTwistStrategy: the handle's rotational symmetry when perception does not give it (rad, positive) (default 3.14159)</input_port>
      <input_port name="handle" type="std::string">adaptive_bt/JointTwistStrategy: bar: perception must measure the handle's angle; round: the jaws grip the head at any angle (an e-stop's) (default bar)</input_port>
      <input_port name="tree" type="std::string">adaptive_bt/SubtreeStrategy: ID of the &lt;BehaviorTree&gt; of the document that is the strategy (required)</input_port>
    </Action>
    <Condition ID="StrategyCondition">
      <input_port name="type" type="std::string">lookup name of the condition's class (e.g. adaptive_bt/EffortLimitCondition); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="reattempt" type="std::string">how a re-attempt after it fired is accounted: counted, regrasp, strategy_switch or not_counted (default: the class's own) [every condition]</input_port>
      <input_port name="state" type="std::string">adaptive_bt/ButtonStateCondition: the latch that completes the task: pressed (latched down) or released (default pressed)</input_port>
      <input_port name="samples" type="int">adaptive_bt/ButtonStateCondition: consecutive new device readings showing it (at least 1) (default 1) | adaptive_bt/EffortSignatureCondition: consecutive readings at or above the threshold (at least 1) (default 5)</input_port>
      <input_port name="stale_after_s" type="double">adaptive_bt/ButtonStateCondition: a device reading older than this cannot judge: not done, a sensor fault (s, positive) (default 0.25) | adaptive_bt/EffortLimitCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1) | adaptive_bt/SensorHealthCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1)</input_port>
      <input_port name="debounce_samples" type="int">adaptive_bt/EffortLimitCondition: consecutive readings over a limit before it fires (at least 1) (default 1)</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/EffortSignatureCondition: the joint whose effort shows the signature (required)</input_port>
      <input_port name="threshold_nm" type="double">adaptive_bt/EffortSignatureCondition: |effort| at or above which a reading counts (N·m, positive; required)</input_port>
      <input_port name="strategies" type="std::vector&lt;std::string&gt;">adaptive_bt/EffortSignatureCondition: strategies during which it can succeed, e.g. &quot;high_torque&quot;; empty: any</input_port>
      <input_port name="joints" type="std::vector&lt;std::string&gt;">adaptive_bt/SensorHealthCondition: the joints to check, e.g. &quot;joint1;joint2&quot; (required)</input_port>
      <input_port name="position_min_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: lowest position the sensor can report, one per joint or one for all (rad; with position_max_rad)</input_port>
      <input_port name="position_max_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: highest position the sensor can report, one per joint or one for all (rad; with position_min_rad)</input_port>
      <input_port name="position_margin_rad" type="double">adaptive_bt/SensorHealthCondition: how far beyond the position range a reading still counts as in range (rad, &gt;= 0) (default 0.05)</input_port>
      <input_port name="max_abs_velocity_rad_s" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |velocity| the sensor can report, one per joint or one for all (rad/s)</input_port>
      <input_port name="max_abs_effort_nm" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |effort| the sensor can report, one per joint or one for all (N·m)</input_port>
    </Condition>
    <Condition ID="TaskCondition">
      <input_port name="type" type="std::string">lookup name of the condition's class (e.g. adaptive_bt/EffortLimitCondition); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="reattempt" type="std::string">how a re-attempt after it fired is accounted: counted, regrasp, strategy_switch or not_counted (default: the class's own) [every condition]</input_port>
      <input_port name="state" type="std::string">adaptive_bt/ButtonStateCondition: the latch that completes the task: pressed (latched down) or released (default pressed)</input_port>
      <input_port name="samples" type="int">adaptive_bt/ButtonStateCondition: consecutive new device readings showing it (at least 1) (default 1) | adaptive_bt/EffortSignatureCondition: consecutive readings at or above the threshold (at least 1) (default 5)</input_port>
      <input_port name="stale_after_s" type="double">adaptive_bt/ButtonStateCondition: a device reading older than this cannot judge: not done, a sensor fault (s, positive) (default 0.25) | adaptive_bt/EffortLimitCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1) | adaptive_bt/SensorHealthCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1)</input_port>
      <input_port name="debounce_samples" type="int">adaptive_bt/EffortLimitCondition: consecutive readings over a limit before it fires (at least 1) (default 1)</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/EffortSignatureCondition: the joint whose effort shows the signature (required)</input_port>
      <input_port name="threshold_nm" type="double">adaptive_bt/EffortSignatureCondition: |effort| at or above which a reading counts (N·m, positive; required)</input_port>
      <input_port name="strategies" type="std::vector&lt;std::string&gt;">adaptive_bt/EffortSignatureCondition: strategies during which it can succeed, e.g. &quot;high_torque&quot;; empty: any</input_port>
      <input_port name="joints" type="std::vector&lt;std::string&gt;">adaptive_bt/SensorHealthCondition: the joints to check, e.g. &quot;joint1;joint2&quot; (required)</input_port>
      <input_port name="position_min_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: lowest position the sensor can report, one per joint or one for all (rad; with position_max_rad)</input_port>
      <input_port name="position_max_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: highest position the sensor can report, one per joint or one for all (rad; with position_min_rad)</input_port>
      <input_port name="position_margin_rad" type="double">adaptive_bt/SensorHealthCondition: how far beyond the position range a reading still counts as in range (rad, &gt;= 0) (default 0.05)</input_port>
      <input_port name="max_abs_velocity_rad_s" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |velocity| the sensor can report, one per joint or one for all (rad/s)</input_port>
      <input_port name="max_abs_effort_nm" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |effort| the sensor can report, one per joint or one for all (N·m)</input_port>
    </Condition>
    <Condition ID="adaptive_bt.IsGrasping">SUCCESS while something is held</Condition>
    <Action ID="adaptive_bt.MoveArmToJoints">
      <input_port name="positions" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;">target joint positions (rad), in the arm's joint order</input_port>
      <input_port name="duration_s" type="double">time for the move (s); default: from speed_rad_s</input_port>
      <input_port name="speed_rad_s" type="double" default="0.5">speed of the joint that moves furthest (rad/s)</input_port>
    </Action>
    <Action ID="adaptive_bt.OpenGripper">
      <input_port name="max_effort_nm" type="double" default="10">gripper torque limit (N·m)</input_port>
      <input_port name="settle_s" type="double" default="0.1">the jaws are done once still for this long (s)</input_port>
      <input_port name="timeout_s" type="double" default="3">FAILURE when not settled by then (s)</input_port>
    </Action>
    <Action ID="adaptive_bt.StopArm">stops the arm's motion</Action>
    <SubTree ID="LetGoAndView"/>
    <SubTree ID="ViewEStop"/>
  </TreeNodesModel>
</root>
