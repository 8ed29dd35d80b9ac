<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- Release the latched e-stop (IDEC HW1X-BV411-R) by twisting its head against the reset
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
       and MotionPlanner: in lockstep with build/bin/sim_demo (task estop_release). -->
  <BehaviorTree ID="Main">
    <AdaptiveTask name="estop_release" max_attempts="3" state_window="0;0" state_bin_width="0.5">
      <Selector name="selector" type="adaptive_bt/CostMinimizingSelector"/>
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
      <input_port name="device" type="std::string">adaptive_bt/ButtonPressStrategy: the button to perceive and press, e.g. estop (required) | adaptive_bt/JointTwistStrategy: device to perceive and grasp (e.g. needle_valve); empty: no approach, the handle is held already | adaptive_bt/SideGraspTwistStrategy: device to perceive and grasp, e.g. needle_valve (required)</input_port>
      <input_port name="press_stroke_m" type="double">adaptive_bt/ButtonPressStrategy: the measured stroke that ends the push: past the latch, short of the end stop (m, positive) (default 0.00775)</input_port>
      <input_port name="max_push_m" type="double">adaptive_bt/ButtonPressStrategy: how deep the push is planned below the perceived head (m, at least press_stroke_m) (default 0.00875)</input_port>
      <input_port name="push_speed_m_s" type="double">adaptive_bt/ButtonPressStrategy: tool speed along the axis while pushing (m/s, positive) (default 0.01)</input_port>
      <input_port name="retract_speed_m_s" type="double">adaptive_bt/ButtonPressStrategy: tool speed back out to the pre-press pose (m/s, positive) (default 0.05)</input_port>
      <input_port name="approach_offset_m" type="double">adaptive_bt/ButtonPressStrategy: distance in front of the head where the approach ends (m, positive) (default 0.02) | adaptive_bt/ItemGraspStrategy: pre-grasp height above the item (m, positive) | adaptive_bt/JointTwistStrategy: distance in front of the handle where the approach ends (m, positive) (default 0.08) | adaptive_bt/SideGraspTwistStrategy: pre-grasp distance back along the approach (m, positive) (default 0.08)</input_port>
      <input_port name="approach_speed_factor" type="double">adaptive_bt/ButtonPressStrategy: speed factor of the planned approach (0, 1] (default 0.2) | adaptive_bt/ItemGraspStrategy: speed factor of the planned approach (0, 1] | adaptive_bt/JointTwistStrategy: speed factor of the planned approach (0, 1] (default 0.2) | adaptive_bt/SideGraspTwistStrategy: speed factor of the planned approach (0, 1] (default 0.2)</input_port>
      <input_port name="min_perception_quality" type="double">adaptive_bt/ButtonPressStrategy: lowest perception quality accepted [0, 1] (default 0.2) | adaptive_bt/ItemGraspStrategy: lowest perception quality accepted [0, 1] | adaptive_bt/JointTwistStrategy: lowest perception quality accepted [0, 1] (default 0.2) | adaptive_bt/SideGraspTwistStrategy: lowest perception quality accepted [0, 1] (default 0.2)</input_port>
      <input_port name="grip_effort_nm" type="double">adaptive_bt/ButtonPressStrategy: gripper effort closing the jaws into a pusher (N·m, positive) (default 5) | adaptive_bt/JointTwistStrategy: gripper effort closing on the handle (N·m, positive) (default 10) | adaptive_bt/SideGraspTwistStrategy: gripper effort closing on the handle (N·m, positive) (default 10)</input_port>
      <input_port name="item" type="std::string">adaptive_bt/ItemGraspStrategy: the item to grasp, usually a blackboard key such as {@item} | adaptive_bt/ItemPlaceStrategy: the item held, usually a blackboard key such as {@item}</input_port>
      <input_port name="grasp_position" type="std::string">adaptive_bt/ItemGraspStrategy: where the grasp was made, written for the place (a blackboard key)</input_port>
      <input_port name="grip_limits_n" type="std::vector&lt;std::string&gt;">adaptive_bt/ItemGraspStrategy: item:limit pairs, the grip force (N) above which each item is damaged (required)</input_port>
      <input_port name="view_q" type="std::vector&lt;double&gt;">adaptive_bt/ItemGraspStrategy: joint positions (rad) from which the wrist camera sees the items (required)</input_port>
      <input_port name="gripper_joint" type="std::string">adaptive_bt/ItemGraspStrategy: the gripper's joint name in the joint state</input_port>
      <input_port name="grip_safety_factor" type="double">adaptive_bt/ItemGraspStrategy: the grip limit divided by this is the safe grip</input_port>
      <input_port name="jaw_lever_m" type="double">adaptive_bt/ItemGraspStrategy: gripper torque to fingertip force (m)</input_port>
      <input_port name="grip_ramp_nm_s" type="double">adaptive_bt/ItemGraspStrategy: how fast the closing effort rises (N·m/s)</input_port>
      <input_port name="grip_ramp_start_nm" type="double">adaptive_bt/ItemGraspStrategy: the closing effort the ramp starts from (N·m)</input_port>
      <input_port name="grasp_speed_m_s" type="double">adaptive_bt/ItemGraspStrategy: speed of the straight descent (m/s, positive) | adaptive_bt/JointTwistStrategy: speed of the straight grasp motion (m/s, positive) (default 0.03) | adaptive_bt/SideGraspTwistStrategy: speed of the straight grasp motion (m/s, positive) (default 0.03)</input_port>
      <input_port name="pre_lift_snapshot" type="std::string">adaptive_bt/ItemGraspStrategy: the name of the effort snapshot taken before lifting</input_port>
      <input_port name="snapshot_readings" type="int">adaptive_bt/ItemGraspStrategy: readings averaged for the snapshot | adaptive_bt/ItemPlaceStrategy: readings averaged for the snapshot</input_port>
      <input_port name="hold_timeout_s" type="double">adaptive_bt/ItemGraspStrategy: how long the closed grip waits for the firm-grip condition (s)</input_port>
      <input_port name="settle_s" type="double">adaptive_bt/ItemGraspStrategy: settling time before a snapshot (s) | adaptive_bt/ItemPlaceStrategy: settling time before a snapshot (s)</input_port>
      <input_port name="place_position_base" type="std::vector&lt;double&gt;">adaptive_bt/ItemPlaceStrategy: x;y;z of the first drop slot in the arm's base frame (m, required)</input_port>
      <input_port name="slot_step_base" type="std::vector&lt;double&gt;">adaptive_bt/ItemPlaceStrategy: x;y;z step from one drop slot to the next (m)</input_port>
      <input_port name="slots" type="int">adaptive_bt/ItemPlaceStrategy: how many drop slots the basket has</input_port>
      <input_port name="carry_height_m" type="double">adaptive_bt/ItemPlaceStrategy: height of the carry above the drop (m)</input_port>
      <input_port name="retract_m" type="double">adaptive_bt/ItemPlaceStrategy: retract after the release (m); default: carry_height_m</input_port>
      <input_port name="max_speed_factor" type="double">adaptive_bt/ItemPlaceStrategy: joint speed factor at a = 1</input_port>
      <input_port name="max_linear_speed_m_s" type="double">adaptive_bt/ItemPlaceStrategy: linear speed of the descent at a = 1 (m/s)</input_port>
      <input_port name="lift_m" type="double">adaptive_bt/ItemPlaceStrategy: how far the lift before weighing goes (m)</input_port>
      <input_port name="lift_speed_m_s" type="double">adaptive_bt/ItemPlaceStrategy: speed of the lift (m/s)</input_port>
      <input_port name="post_lift_snapshot" type="std::string">adaptive_bt/ItemPlaceStrategy: the name of the effort snapshot taken after lifting</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/JointTwistStrategy: the arm joint that twists, e.g. joint6 (required)</input_port>
      <input_port name="direction" type="double">adaptive_bt/JointTwistStrategy: +1 or -1: the joint's direction of turning (default 1) | adaptive_bt/SideGraspTwistStrategy: +1 turns right-handed about the device's +z (closes a valve), -1 opens (default 1)</input_port>
      <input_port name="twist_rad" type="double">adaptive_bt/JointTwistStrategy: angle turned per attempt (rad, positive) (default 0.5) | adaptive_bt/SideGraspTwistStrategy: the longest turn of one attempt (rad) (default 1.5)</input_port>
      <input_port name="speed_rad_s" type="double">adaptive_bt/JointTwistStrategy: joint speed while twisting (rad/s, positive) (default 0.5)</input_port>
      <input_port name="wind_speed_rad_s" type="double">adaptive_bt/JointTwistStrategy: joint speed winding back during a regrasp (rad/s); default: speed_rad_s</input_port>
      <input_port name="limit_margin_rad" type="double">adaptive_bt/JointTwistStrategy: distance kept from the joint's range limit; a regrasp comes first (rad, &gt;= 0) (default 0.1)</input_port>
      <input_port name="handle_symmetry_rad" type="double">adaptive_bt/JointTwistStrategy: the handle's rotational symmetry when perception does not give it (rad, positive) (default 3.14159)</input_port>
      <input_port name="handle" type="std::string">adaptive_bt/JointTwistStrategy: bar: perception must measure the handle's angle; round: the jaws grip the head at any angle (an e-stop's) (default bar)</input_port>
      <input_port name="view_distance_m" type="double">adaptive_bt/JointTwistStrategy: letting go of another strategy's grasp, the tool first steps back this far in front of the hub to perceive (m, positive) (default 0.25) | adaptive_bt/SideGraspTwistStrategy: letting go, the tool first steps back this far in front of the hub to perceive (m, positive) (default 0.25)</input_port>
      <input_port name="min_twist_rad" type="double">adaptive_bt/SideGraspTwistStrategy: a shorter possible turn than this asks for a regrasp (rad, positive) (default 0.3)</input_port>
      <input_port name="twist_speed_rad_s" type="double">adaptive_bt/SideGraspTwistStrategy: the handle's angular speed while turning (rad/s, positive) (default 0.12)</input_port>
      <input_port name="grasp_radius_m" type="double">adaptive_bt/SideGraspTwistStrategy: where the handle is held, from the stem: a T-bar's end, a wheel's rim (m, positive) (default 0.0275)</input_port>
      <input_port name="tilt_rad" type="double">adaptive_bt/SideGraspTwistStrategy: the approach tilted from along the stem towards the hub (rad, |tilt| &lt; pi/2) (default 0.785)</input_port>
      <input_port name="rim_candidates" type="int">adaptive_bt/SideGraspTwistStrategy: &gt; 0: a rim, held at this many places round it; 0: the handle's ends (default 0)</input_port>
      <input_port name="tree" type="std::string">adaptive_bt/SubtreeStrategy: ID of the &lt;BehaviorTree&gt; of the document that is the strategy (required)</input_port>
    </Action>
    <Condition ID="StrategyCondition">
      <input_port name="type" type="std::string">lookup name of the condition's class (e.g. adaptive_bt/EffortLimitCondition); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="reattempt" type="std::string">how a re-attempt after it fired is accounted: counted, regrasp, strategy_switch or not_counted (default: the class's own) [every condition]</input_port>
      <input_port name="state" type="std::string">adaptive_bt/ButtonStateCondition: the latch that completes the task: pressed (latched down) or released (default pressed)</input_port>
      <input_port name="samples" type="int">adaptive_bt/ButtonStateCondition: consecutive new device readings showing it (at least 1) (default 1) | adaptive_bt/EffortSignatureCondition: consecutive readings at or above the threshold (at least 1) (default 5) | adaptive_bt/GripperFirmCondition: consecutive readings that must agree | adaptive_bt/ValveSeatedCondition: consecutive readings the rise must last (longer than the window) (default 40)</input_port>
      <input_port name="stale_after_s" type="double">adaptive_bt/ButtonStateCondition: a device reading older than this cannot judge: not done, a sensor fault (s, positive) (default 0.25) | adaptive_bt/EffortLimitCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1) | adaptive_bt/GripperSpikeCondition: a joint state older than this is a sensor fault (s) | adaptive_bt/ObjectSlipCondition: a joint state older than this is a sensor fault (s) | adaptive_bt/SensorHealthCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1)</input_port>
      <input_port name="debounce_samples" type="int">adaptive_bt/EffortLimitCondition: consecutive readings over a limit before it fires (at least 1) (default 1) | adaptive_bt/GripperSpikeCondition: consecutive readings above it | adaptive_bt/ObjectSlipCondition: consecutive readings that must agree</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/EffortSignatureCondition: the joint whose effort shows the signature (required) | adaptive_bt/GripperFirmCondition: the gripper's joint name | adaptive_bt/GripperSpikeCondition: the gripper's joint name | adaptive_bt/ObjectSlipCondition: the gripper's joint name</input_port>
      <input_port name="threshold_nm" type="double">adaptive_bt/EffortSignatureCondition: |effort| at or above which a reading counts (N·m, positive; required)</input_port>
      <input_port name="strategies" type="std::vector&lt;std::string&gt;">adaptive_bt/EffortSignatureCondition: strategies during which it can succeed, e.g. &quot;high_torque&quot;; empty: any | adaptive_bt/TaskGoalReachedCondition: the strategies it applies to; empty: any | adaptive_bt/ValveSeatedCondition: the strategies it applies to; empty: any</input_port>
      <input_port name="firm_effort_nm" type="double">adaptive_bt/GripperFirmCondition: the least gripper effort that is firm (N·m)</input_port>
      <input_port name="limit_fraction" type="double">adaptive_bt/GripperFirmCondition: firm also needs this fraction of the strategy's gripper limit</input_port>
      <input_port name="closed_position_rad" type="double">adaptive_bt/GripperFirmCondition: a jaw at this angle has closed on nothing (rad) | adaptive_bt/ObjectSlipCondition: a jaw at this angle holds nothing (rad)</input_port>
      <input_port name="fraction" type="double">adaptive_bt/GripperSpikeCondition: fires above this fraction of the strategy's gripper limit</input_port>
      <input_port name="closing_tolerance_rad" type="double">adaptive_bt/ObjectSlipCondition: the jaw closing past its held position by more than this is a slip (rad)</input_port>
      <input_port name="min_hold_effort_nm" type="double">adaptive_bt/ObjectSlipCondition: a closing effort below this is a slip (N·m)</input_port>
      <input_port name="joints" type="std::vector&lt;std::string&gt;">adaptive_bt/SensorHealthCondition: the joints to check, e.g. &quot;joint1;joint2&quot; (required) | adaptive_bt/ValveSeatedCondition: the joints whose efforts are watched; default joint1;...;joint6</input_port>
      <input_port name="position_min_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: lowest position the sensor can report, one per joint or one for all (rad; with position_max_rad)</input_port>
      <input_port name="position_max_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: highest position the sensor can report, one per joint or one for all (rad; with position_min_rad)</input_port>
      <input_port name="position_margin_rad" type="double">adaptive_bt/SensorHealthCondition: how far beyond the position range a reading still counts as in range (rad, &gt;= 0) (default 0.05)</input_port>
      <input_port name="max_abs_velocity_rad_s" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |velocity| the sensor can report, one per joint or one for all (rad/s)</input_port>
      <input_port name="max_abs_effort_nm" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |effort| the sensor can report, one per joint or one for all (N·m)</input_port>
      <input_port name="reached_when" type="std::string">adaptive_bt/TaskGoalReachedCondition: at_least: value &gt;= goal - tolerance; at_most: value &lt;= goal + tolerance (default at_least)</input_port>
      <input_port name="tolerance" type="double">adaptive_bt/TaskGoalReachedCondition: in the task state's unit (not negative) (default 0)</input_port>
      <input_port name="rise_rate_nm_s" type="double">adaptive_bt/ValveSeatedCondition: the joint efforts' rise (norm, N·m/s) that marks the seat's stop (default 10)</input_port>
      <input_port name="window_s" type="double">adaptive_bt/ValveSeatedCondition: the rise is measured over this window (s) (default 0.05)</input_port>
      <input_port name="average_readings" type="int">adaptive_bt/ValveSeatedCondition: readings averaged at each end of the window (default 5)</input_port>
      <input_port name="steady_s" type="double">adaptive_bt/ValveSeatedCondition: the turn must have been steady this long (s, at least window_s) (default 0.3)</input_port>
      <input_port name="min_speed_rad_s" type="double">adaptive_bt/ValveSeatedCondition: the joint speeds' norm must stay above this (rad/s) (default 0.02)</input_port>
      <input_port name="min_turn_rate_rad_s" type="double">adaptive_bt/ValveSeatedCondition: the valve's measured rotation must advance at least this fast (rad/s, positive) (default 0.05)</input_port>
    </Condition>
    <Condition ID="TaskCondition">
      <input_port name="type" type="std::string">lookup name of the condition's class (e.g. adaptive_bt/EffortLimitCondition); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="reattempt" type="std::string">how a re-attempt after it fired is accounted: counted, regrasp, strategy_switch or not_counted (default: the class's own) [every condition]</input_port>
      <input_port name="state" type="std::string">adaptive_bt/ButtonStateCondition: the latch that completes the task: pressed (latched down) or released (default pressed)</input_port>
      <input_port name="samples" type="int">adaptive_bt/ButtonStateCondition: consecutive new device readings showing it (at least 1) (default 1) | adaptive_bt/EffortSignatureCondition: consecutive readings at or above the threshold (at least 1) (default 5) | adaptive_bt/GripperFirmCondition: consecutive readings that must agree | adaptive_bt/ValveSeatedCondition: consecutive readings the rise must last (longer than the window) (default 40)</input_port>
      <input_port name="stale_after_s" type="double">adaptive_bt/ButtonStateCondition: a device reading older than this cannot judge: not done, a sensor fault (s, positive) (default 0.25) | adaptive_bt/EffortLimitCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1) | adaptive_bt/GripperSpikeCondition: a joint state older than this is a sensor fault (s) | adaptive_bt/ObjectSlipCondition: a joint state older than this is a sensor fault (s) | adaptive_bt/SensorHealthCondition: a joint state older than this is a sensor fault (s, positive) (default 0.1)</input_port>
      <input_port name="debounce_samples" type="int">adaptive_bt/EffortLimitCondition: consecutive readings over a limit before it fires (at least 1) (default 1) | adaptive_bt/GripperSpikeCondition: consecutive readings above it | adaptive_bt/ObjectSlipCondition: consecutive readings that must agree</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/EffortSignatureCondition: the joint whose effort shows the signature (required) | adaptive_bt/GripperFirmCondition: the gripper's joint name | adaptive_bt/GripperSpikeCondition: the gripper's joint name | adaptive_bt/ObjectSlipCondition: the gripper's joint name</input_port>
      <input_port name="threshold_nm" type="double">adaptive_bt/EffortSignatureCondition: |effort| at or above which a reading counts (N·m, positive; required)</input_port>
      <input_port name="strategies" type="std::vector&lt;std::string&gt;">adaptive_bt/EffortSignatureCondition: strategies during which it can succeed, e.g. &quot;high_torque&quot;; empty: any | adaptive_bt/TaskGoalReachedCondition: the strategies it applies to; empty: any | adaptive_bt/ValveSeatedCondition: the strategies it applies to; empty: any</input_port>
      <input_port name="firm_effort_nm" type="double">adaptive_bt/GripperFirmCondition: the least gripper effort that is firm (N·m)</input_port>
      <input_port name="limit_fraction" type="double">adaptive_bt/GripperFirmCondition: firm also needs this fraction of the strategy's gripper limit</input_port>
      <input_port name="closed_position_rad" type="double">adaptive_bt/GripperFirmCondition: a jaw at this angle has closed on nothing (rad) | adaptive_bt/ObjectSlipCondition: a jaw at this angle holds nothing (rad)</input_port>
      <input_port name="fraction" type="double">adaptive_bt/GripperSpikeCondition: fires above this fraction of the strategy's gripper limit</input_port>
      <input_port name="closing_tolerance_rad" type="double">adaptive_bt/ObjectSlipCondition: the jaw closing past its held position by more than this is a slip (rad)</input_port>
      <input_port name="min_hold_effort_nm" type="double">adaptive_bt/ObjectSlipCondition: a closing effort below this is a slip (N·m)</input_port>
      <input_port name="joints" type="std::vector&lt;std::string&gt;">adaptive_bt/SensorHealthCondition: the joints to check, e.g. &quot;joint1;joint2&quot; (required) | adaptive_bt/ValveSeatedCondition: the joints whose efforts are watched; default joint1;...;joint6</input_port>
      <input_port name="position_min_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: lowest position the sensor can report, one per joint or one for all (rad; with position_max_rad)</input_port>
      <input_port name="position_max_rad" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: highest position the sensor can report, one per joint or one for all (rad; with position_min_rad)</input_port>
      <input_port name="position_margin_rad" type="double">adaptive_bt/SensorHealthCondition: how far beyond the position range a reading still counts as in range (rad, &gt;= 0) (default 0.05)</input_port>
      <input_port name="max_abs_velocity_rad_s" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |velocity| the sensor can report, one per joint or one for all (rad/s)</input_port>
      <input_port name="max_abs_effort_nm" type="std::vector&lt;double&gt;">adaptive_bt/SensorHealthCondition: largest |effort| the sensor can report, one per joint or one for all (N·m)</input_port>
      <input_port name="reached_when" type="std::string">adaptive_bt/TaskGoalReachedCondition: at_least: value &gt;= goal - tolerance; at_most: value &lt;= goal + tolerance (default at_least)</input_port>
      <input_port name="tolerance" type="double">adaptive_bt/TaskGoalReachedCondition: in the task state's unit (not negative) (default 0)</input_port>
      <input_port name="rise_rate_nm_s" type="double">adaptive_bt/ValveSeatedCondition: the joint efforts' rise (norm, N·m/s) that marks the seat's stop (default 10)</input_port>
      <input_port name="window_s" type="double">adaptive_bt/ValveSeatedCondition: the rise is measured over this window (s) (default 0.05)</input_port>
      <input_port name="average_readings" type="int">adaptive_bt/ValveSeatedCondition: readings averaged at each end of the window (default 5)</input_port>
      <input_port name="steady_s" type="double">adaptive_bt/ValveSeatedCondition: the turn must have been steady this long (s, at least window_s) (default 0.3)</input_port>
      <input_port name="min_speed_rad_s" type="double">adaptive_bt/ValveSeatedCondition: the joint speeds' norm must stay above this (rad/s) (default 0.02)</input_port>
      <input_port name="min_turn_rate_rad_s" type="double">adaptive_bt/ValveSeatedCondition: the valve's measured rotation must advance at least this fast (rad/s, positive) (default 0.05)</input_port>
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
