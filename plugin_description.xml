<!-- The plugins shipped with adaptive_bt: the one list. Lookup names are adaptive_bt/<ClassName>;
     each class is declared in adaptive_bt/<namespace>/<snake_case_name>.h. The build generates
     from this file each library's pluginlib exports and the in-process registry of
     addShippedPlugins() (cmake/generate_plugin_sources.py), so nothing else lists them.
     A strategy, condition, selector or estimator lists the parameters it reads as
     <parameter name="" type="" default="">meaning</parameter>: the Groot2 models of the trees
     declare them (docs/engine.md, "Groot2"); pluginlib ignores these elements. -->
<class_libraries>
<library path="lib/libadaptive_bt_selectors">
  <class name="adaptive_bt/CostMinimizingSelector" type="adaptive_bt::selectors::CostMinimizingSelector" base_class_type="adaptive_bt::StrategySelector">
    <description>Selects the strategy with the least estimated time to finish among those recorded efforts show to be safe.</description>
    <parameter name="speed_alphas" type="std::vector&lt;double&gt;">α_i &gt;= 0, in the order of the estimator&apos;s effort changes: a continuous strategy gets a = clamp(max(a_L, 1 − Σ α_i |ΔT_i|)) (the appendix&apos;s a_H(s)); empty: a = 1 clamped to its range</parameter>
  </class>
  <class name="adaptive_bt/FixedOrderSelector" type="adaptive_bt::selectors::FixedOrderSelector" base_class_type="adaptive_bt::StrategySelector">
    <description>Selects the first strategy in a fixed order not ruled out in the trial, like a Fallback.</description>
    <parameter name="order" type="std::vector&lt;std::string&gt;">strategy names in the order they are tried, e.g. &quot;low_torque;high_torque&quot;; empty: the order of the &lt;Strategy&gt; elements</parameter>
  </class>
</library>
<library path="lib/libadaptive_bt_estimators">
  <class name="adaptive_bt/ValveRotationEstimator" type="adaptive_bt::estimators::ValveRotationEstimator" base_class_type="adaptive_bt::TaskStateEstimator">
    <description>Estimates a valve's rotation away from tight, shifting a tightening trial so tight reads 0.</description>
    <parameter name="mode" type="std::string" default="tighten">tighten (state: rotation left to closed) or loosen (state: rotation turned open)</parameter>
    <parameter name="default_rotation_rad" type="double" default="12.6">tighten: the state (rotation left to closed) while the required rotation is unknown (rad, positive)</parameter>
    <parameter name="target_rotation_rad" type="double" default="3.14">loosen: the requested angle open, the goal (rad, positive)</parameter>
  </class>
  <class name="adaptive_bt/ButtonStateEstimator" type="adaptive_bt::estimators::ButtonStateEstimator" base_class_type="adaptive_bt::TaskStateEstimator">
    <description>Reports a latching button as on (1) or off (0).</description>
    <parameter name="mode" type="std::string" default="press">press (done when latched) or release (done when released)</parameter>
  </class>
  <class name="adaptive_bt/ObjectWeightEstimator" type="adaptive_bt::estimators::ObjectWeightEstimator" base_class_type="adaptive_bt::TaskStateEstimator">
    <description>Estimates an object's load from the joint-effort change when lifting it.</description>
    <parameter name="pre_snapshot" type="std::string" default="pre_lift">name of the effort snapshot taken before lifting</parameter>
    <parameter name="post_snapshot" type="std::string" default="post_lift">name of the effort snapshot taken after lifting</parameter>
  </class>
</library>
<library path="lib/libadaptive_bt_conditions">
  <class name="adaptive_bt/EffortLimitCondition" type="adaptive_bt::conditions::EffortLimitCondition" base_class_type="adaptive_bt::Condition">
    <description>Fails when a joint effort exceeds the running strategy's safe limit or the joint state is stale.</description>
    <parameter name="stale_after_s" type="double" default="0.1">a joint state older than this is a sensor fault (s, positive)</parameter>
    <parameter name="debounce_samples" type="int" default="1">consecutive readings over a limit before it fires (at least 1)</parameter>
  </class>
  <class name="adaptive_bt/EffortSignatureCondition" type="adaptive_bt::conditions::EffortSignatureCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: a joint effort held at or above a threshold (e.g. a tightened valve).</description>
    <parameter name="joint" type="std::string">the joint whose effort shows the signature (required)</parameter>
    <parameter name="threshold_nm" type="double">|effort| at or above which a reading counts (N·m, positive; required)</parameter>
    <parameter name="samples" type="int" default="5">consecutive readings at or above the threshold (at least 1)</parameter>
    <parameter name="strategies" type="std::vector&lt;std::string&gt;">strategies during which it can succeed, e.g. &quot;high_torque&quot;; empty: any</parameter>
  </class>
  <class name="adaptive_bt/ValveSeatedCondition" type="adaptive_bt::conditions::ValveSeatedCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: the valve is tight, from the steep rise of the joint efforts when a steady turn meets its seat.</description>
    <parameter name="joints" type="std::vector&lt;std::string&gt;">the joints whose efforts are watched; default joint1;...;joint6</parameter>
    <parameter name="rise_rate_nm_s" type="double" default="10">the joint efforts&apos; rise (norm, N·m/s) that marks the seat&apos;s stop</parameter>
    <parameter name="window_s" type="double" default="0.05">the rise is measured over this window (s)</parameter>
    <parameter name="average_readings" type="int" default="5">readings averaged at each end of the window</parameter>
    <parameter name="samples" type="int" default="40">consecutive readings the rise must last (longer than the window)</parameter>
    <parameter name="steady_s" type="double" default="0.3">the turn must have been steady this long (s, at least window_s)</parameter>
    <parameter name="min_speed_rad_s" type="double" default="0.02">the joint speeds&apos; norm must stay above this (rad/s)</parameter>
    <parameter name="min_turn_rate_rad_s" type="double" default="0.05">the valve&apos;s measured rotation must advance at least this fast (rad/s, positive)</parameter>
    <parameter name="strategies" type="std::vector&lt;std::string&gt;">the strategies it applies to; empty: any</parameter>
  </class>
  <class name="adaptive_bt/TaskGoalReachedCondition" type="adaptive_bt::conditions::TaskGoalReachedCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: the estimated task state has reached its goal (e.g. a valve loosened to the requested angle).</description>
    <parameter name="reached_when" type="std::string" default="at_least">at_least: value &gt;= goal - tolerance; at_most: value &lt;= goal + tolerance</parameter>
    <parameter name="tolerance" type="double" default="0">in the task state&apos;s unit (not negative)</parameter>
    <parameter name="strategies" type="std::vector&lt;std::string&gt;">the strategies it applies to; empty: any</parameter>
  </class>
  <class name="adaptive_bt/SensorHealthCondition" type="adaptive_bt::conditions::SensorHealthCondition" base_class_type="adaptive_bt::Condition">
    <description>Fail-safe: fires as a sensor fault when the joint state is missing, stale, not a number or out of the sensor's range.</description>
    <parameter name="joints" type="std::vector&lt;std::string&gt;">the joints to check, e.g. &quot;joint1;joint2&quot; (required)</parameter>
    <parameter name="stale_after_s" type="double" default="0.1">a joint state older than this is a sensor fault (s, positive)</parameter>
    <parameter name="position_min_rad" type="std::vector&lt;double&gt;">lowest position the sensor can report, one per joint or one for all (rad; with position_max_rad)</parameter>
    <parameter name="position_max_rad" type="std::vector&lt;double&gt;">highest position the sensor can report, one per joint or one for all (rad; with position_min_rad)</parameter>
    <parameter name="position_margin_rad" type="double" default="0.05">how far beyond the position range a reading still counts as in range (rad, >= 0)</parameter>
    <parameter name="max_abs_velocity_rad_s" type="std::vector&lt;double&gt;">largest |velocity| the sensor can report, one per joint or one for all (rad/s)</parameter>
    <parameter name="max_abs_effort_nm" type="std::vector&lt;double&gt;">largest |effort| the sensor can report, one per joint or one for all (N·m)</parameter>
  </class>
  <class name="adaptive_bt/ButtonStateCondition" type="adaptive_bt::conditions::ButtonStateCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: a latching button (an e-stop) measured pressed (latched down) or released; not done while its state is missing or stale.</description>
    <parameter name="state" type="std::string" default="pressed">the latch that completes the task: pressed (latched down) or released</parameter>
    <parameter name="samples" type="int" default="1">consecutive new device readings showing it (at least 1)</parameter>
    <parameter name="stale_after_s" type="double" default="0.25">a device reading older than this cannot judge: not done, a sensor fault (s, positive)</parameter>
  </class>
  <class name="adaptive_bt/GripperFirmCondition" type="adaptive_bt::conditions::GripperFirmCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: the gripper holds an object firmly (its effort at or above a threshold with the jaw stopped short of closed).</description>
    <parameter name="joint" type="std::string">the gripper&apos;s joint name</parameter>
    <parameter name="firm_effort_nm" type="double">the least gripper effort that is firm (N·m)</parameter>
    <parameter name="limit_fraction" type="double">firm also needs this fraction of the strategy&apos;s gripper limit</parameter>
    <parameter name="closed_position_rad" type="double">a jaw at this angle has closed on nothing (rad)</parameter>
    <parameter name="samples" type="int">consecutive readings that must agree</parameter>
  </class>
  <class name="adaptive_bt/GripperSpikeCondition" type="adaptive_bt::conditions::GripperSpikeCondition" base_class_type="adaptive_bt::Condition">
    <description>Fires on a spike in gripper effort near the running strategy's grip limit for a fragile item.</description>
    <parameter name="joint" type="std::string">the gripper&apos;s joint name</parameter>
    <parameter name="fraction" type="double">fires above this fraction of the strategy&apos;s gripper limit</parameter>
    <parameter name="debounce_samples" type="int">consecutive readings above it</parameter>
    <parameter name="stale_after_s" type="double">a joint state older than this is a sensor fault (s)</parameter>
  </class>
  <class name="adaptive_bt/ObjectSlipCondition" type="adaptive_bt::conditions::ObjectSlipCondition" base_class_type="adaptive_bt::Condition">
    <description>Fires when the held object slips, from the gripper's measured position and effort.</description>
    <parameter name="joint" type="std::string">the gripper&apos;s joint name</parameter>
    <parameter name="closing_tolerance_rad" type="double">the jaw closing past its held position by more than this is a slip (rad)</parameter>
    <parameter name="closed_position_rad" type="double">a jaw at this angle holds nothing (rad)</parameter>
    <parameter name="min_hold_effort_nm" type="double">a closing effort below this is a slip (N·m)</parameter>
    <parameter name="debounce_samples" type="int">consecutive readings that must agree</parameter>
    <parameter name="stale_after_s" type="double">a joint state older than this is a sensor fault (s)</parameter>
  </class>
</library>
<library path="lib/libadaptive_bt_strategies">
  <class name="adaptive_bt/SubtreeStrategy" type="adaptive_bt::strategies::SubtreeStrategy" base_class_type="adaptive_bt::Strategy">
    <description>A strategy whose subtree is a BehaviorTree of the document, built from registered node types.</description>
    <parameter name="tree" type="std::string">ID of the &lt;BehaviorTree&gt; of the document that is the strategy (required)</parameter>
  </class>
  <class name="adaptive_bt/JointTwistStrategy" type="adaptive_bt::strategies::JointTwistStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Twists a grasped device by turning one arm joint through a bounded angle at a set speed.</description>
    <parameter name="joint" type="std::string">the arm joint that twists, e.g. joint6 (required)</parameter>
    <parameter name="direction" type="double" default="1">+1 or -1: the joint&apos;s direction of turning</parameter>
    <parameter name="twist_rad" type="double" default="0.5">angle turned per attempt (rad, positive)</parameter>
    <parameter name="speed_rad_s" type="double" default="0.5">joint speed while twisting (rad/s, positive)</parameter>
    <parameter name="wind_speed_rad_s" type="double">joint speed winding back during a regrasp (rad/s); default: speed_rad_s</parameter>
    <parameter name="limit_margin_rad" type="double" default="0.1">distance kept from the joint&apos;s range limit; a regrasp comes first (rad, >= 0)</parameter>
    <parameter name="grip_effort_nm" type="double" default="10">gripper effort closing on the handle (N·m, positive)</parameter>
    <parameter name="device" type="std::string">device to perceive and grasp (e.g. needle_valve); empty: no approach, the handle is held already</parameter>
    <parameter name="approach_offset_m" type="double" default="0.08">distance in front of the handle where the approach ends (m, positive)</parameter>
    <parameter name="approach_speed_factor" type="double" default="0.2">speed factor of the planned approach (0, 1]</parameter>
    <parameter name="grasp_speed_m_s" type="double" default="0.03">speed of the straight grasp motion (m/s, positive)</parameter>
    <parameter name="min_perception_quality" type="double" default="0.2">lowest perception quality accepted [0, 1]</parameter>
    <parameter name="handle_symmetry_rad" type="double" default="3.14159">the handle&apos;s rotational symmetry when perception does not give it (rad, positive)</parameter>
    <parameter name="handle" type="std::string" default="bar">bar: perception must measure the handle&apos;s angle; round: the jaws grip the head at any angle (an e-stop&apos;s)</parameter>
    <parameter name="view_distance_m" type="double" default="0.25">letting go of another strategy&apos;s grasp, the tool first steps back this far in front of the hub to perceive (m, positive)</parameter>
  </class>
  <class name="adaptive_bt/SideGraspTwistStrategy" type="adaptive_bt::strategies::SideGraspTwistStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Grasps a valve's handle from the side and turns it with the whole arm about the stem (the paper's high-torque strategy).</description>
    <parameter name="device" type="std::string">device to perceive and grasp, e.g. needle_valve (required)</parameter>
    <parameter name="direction" type="double" default="1">+1 turns right-handed about the device&apos;s +z (closes a valve), -1 opens</parameter>
    <parameter name="twist_rad" type="double" default="1.5">the longest turn of one attempt (rad)</parameter>
    <parameter name="min_twist_rad" type="double" default="0.3">a shorter possible turn than this asks for a regrasp (rad, positive)</parameter>
    <parameter name="twist_speed_rad_s" type="double" default="0.12">the handle&apos;s angular speed while turning (rad/s, positive)</parameter>
    <parameter name="grasp_radius_m" type="double" default="0.0275">where the handle is held, from the stem: a T-bar&apos;s end, a wheel&apos;s rim (m, positive)</parameter>
    <parameter name="tilt_rad" type="double" default="0.785">the approach tilted from along the stem towards the hub (rad, |tilt| &lt; pi/2)</parameter>
    <parameter name="rim_candidates" type="int" default="0">&gt; 0: a rim, held at this many places round it; 0: the handle&apos;s ends</parameter>
    <parameter name="grip_effort_nm" type="double" default="10">gripper effort closing on the handle (N·m, positive)</parameter>
    <parameter name="approach_offset_m" type="double" default="0.08">pre-grasp distance back along the approach (m, positive)</parameter>
    <parameter name="approach_speed_factor" type="double" default="0.2">speed factor of the planned approach (0, 1]</parameter>
    <parameter name="grasp_speed_m_s" type="double" default="0.03">speed of the straight grasp motion (m/s, positive)</parameter>
    <parameter name="min_perception_quality" type="double" default="0.2">lowest perception quality accepted [0, 1]</parameter>
    <parameter name="view_distance_m" type="double" default="0.25">letting go, the tool first steps back this far in front of the hub to perceive (m, positive)</parameter>
  </class>
  <class name="adaptive_bt/ButtonPressStrategy" type="adaptive_bt::strategies::ButtonPressStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Presses a push-lock button: perceives it, approaches on its axis, pushes a bounded stroke at a set speed, retracts.</description>
    <parameter name="device" type="std::string">the button to perceive and press, e.g. estop (required)</parameter>
    <parameter name="press_stroke_m" type="double" default="0.00775">the measured stroke that ends the push: past the latch, short of the end stop (m, positive)</parameter>
    <parameter name="max_push_m" type="double" default="0.00875">how deep the push is planned below the perceived head (m, at least press_stroke_m)</parameter>
    <parameter name="push_speed_m_s" type="double" default="0.01">tool speed along the axis while pushing (m/s, positive)</parameter>
    <parameter name="retract_speed_m_s" type="double" default="0.05">tool speed back out to the pre-press pose (m/s, positive)</parameter>
    <parameter name="approach_offset_m" type="double" default="0.02">distance in front of the head where the approach ends (m, positive)</parameter>
    <parameter name="approach_speed_factor" type="double" default="0.2">speed factor of the planned approach (0, 1]</parameter>
    <parameter name="min_perception_quality" type="double" default="0.2">lowest perception quality accepted [0, 1]</parameter>
    <parameter name="grip_effort_nm" type="double" default="5">gripper effort closing the jaws into a pusher (N·m, positive)</parameter>
  </class>
  <class name="adaptive_bt/ItemGraspStrategy" type="adaptive_bt::strategies::ItemGraspStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Perceives a grocery item, approaches and grasps it, closing until firm within the item's grip limit.</description>
    <parameter name="item" type="std::string">the item to grasp, usually a blackboard key such as {@item}</parameter>
    <parameter name="grasp_position" type="std::string">where the grasp was made, written for the place (a blackboard key)</parameter>
    <parameter name="grip_limits_n" type="std::vector&lt;std::string&gt;">item:limit pairs, the grip force (N) above which each item is damaged (required)</parameter>
    <parameter name="view_q" type="std::vector&lt;double&gt;">joint positions (rad) from which the wrist camera sees the items (required)</parameter>
    <parameter name="gripper_joint" type="std::string">the gripper&apos;s joint name in the joint state</parameter>
    <parameter name="grip_safety_factor" type="double">the grip limit divided by this is the safe grip</parameter>
    <parameter name="jaw_lever_m" type="double">gripper torque to fingertip force (m)</parameter>
    <parameter name="grip_ramp_nm_s" type="double">how fast the closing effort rises (N·m/s)</parameter>
    <parameter name="grip_ramp_start_nm" type="double">the closing effort the ramp starts from (N·m)</parameter>
    <parameter name="approach_offset_m" type="double">pre-grasp height above the item (m, positive)</parameter>
    <parameter name="approach_speed_factor" type="double">speed factor of the planned approach (0, 1]</parameter>
    <parameter name="grasp_speed_m_s" type="double">speed of the straight descent (m/s, positive)</parameter>
    <parameter name="min_perception_quality" type="double">lowest perception quality accepted [0, 1]</parameter>
    <parameter name="pre_lift_snapshot" type="std::string">the name of the effort snapshot taken before lifting</parameter>
    <parameter name="snapshot_readings" type="int">readings averaged for the snapshot</parameter>
    <parameter name="hold_timeout_s" type="double">how long the closed grip waits for the firm-grip condition (s)</parameter>
    <parameter name="settle_s" type="double">settling time before a snapshot (s)</parameter>
  </class>
  <class name="adaptive_bt/ItemPlaceStrategy" type="adaptive_bt::strategies::ItemPlaceStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Carries a held item to the basket at a selected speed factor, releases it and retracts; lifts and weighs it first.</description>
    <parameter name="item" type="std::string">the item held, usually a blackboard key such as {@item}</parameter>
    <parameter name="place_position_base" type="std::vector&lt;double&gt;">x;y;z of the first drop slot in the arm&apos;s base frame (m, required)</parameter>
    <parameter name="slot_step_base" type="std::vector&lt;double&gt;">x;y;z step from one drop slot to the next (m)</parameter>
    <parameter name="slots" type="int">how many drop slots the basket has</parameter>
    <parameter name="carry_height_m" type="double">height of the carry above the drop (m)</parameter>
    <parameter name="retract_m" type="double">retract after the release (m); default: carry_height_m</parameter>
    <parameter name="max_speed_factor" type="double">joint speed factor at a = 1</parameter>
    <parameter name="max_linear_speed_m_s" type="double">linear speed of the descent at a = 1 (m/s)</parameter>
    <parameter name="lift_m" type="double">how far the lift before weighing goes (m)</parameter>
    <parameter name="lift_speed_m_s" type="double">speed of the lift (m/s)</parameter>
    <parameter name="post_lift_snapshot" type="std::string">the name of the effort snapshot taken after lifting</parameter>
    <parameter name="snapshot_readings" type="int">readings averaged for the snapshot</parameter>
    <parameter name="settle_s" type="double">settling time before a snapshot (s)</parameter>
  </class>
</library>
<library path="lib/libadaptive_bt_test_leaves">
  <class name="adaptive_bt/TestLeavesLibrary" type="adaptive_bt::TestLeavesLibrary" base_class_type="adaptive_bt::NodeLibrary">
    <description>The scripted test leaves of bt_run (TestAction, TestCondition, TestHasKey) as a node library.</description>
  </class>
</library>
<library path="lib/libadaptive_bt_robot_actions">
  <class name="adaptive_bt/RobotActionsLibrary" type="adaptive_bt::robot_actions::RobotActionsLibrary" base_class_type="adaptive_bt::NodeLibrary">
    <description>Generic robot actions on the robot interfaces: move the arm to joints, open and close the gripper, walk the base, stop the arm, is grasping.</description>
  </class>
</library>
<library path="lib/libadaptive_bt_nodelets">
  <class name="adaptive_bt/HardwareNodelet" type="adaptive_bt::nodelets::HardwareNodelet" base_class_type="nodelet::Nodelet">
    <description>Runs a Hardware backend at its control rate and serves joint states, tf, /clock and the arm, gripper and base actions.</description>
  </class>
  <class name="adaptive_bt/SimHardware" type="adaptive_bt::nodelets::SimHardware" base_class_type="adaptive_bt::Hardware">
    <description>The simulated Z1 on its quadruped base, with devices, objects and the wrist camera from a scene YAML, as Hardware.</description>
  </class>
  <class name="adaptive_bt/PerceptionNodelet" type="adaptive_bt::nodelets::PerceptionNodelet" base_class_type="nodelet::Nodelet">
    <description>Perceives a device's pose and handle angle in the wrist camera's next image on request (the perceive_device action), and broadcasts its tags through tf.</description>
  </class>
  <class name="adaptive_bt/PlanningNodelet" type="adaptive_bt::nodelets::PlanningNodelet" base_class_type="nodelet::Nodelet">
    <description>Plans collision-free joint-space and Cartesian arm motions on request (the plan_motion action), on a worker thread, preemptable.</description>
  </class>
</library>
<library path="lib/libadaptive_bt_executor_nodelets">
  <class name="adaptive_bt/ExecutorNodelet" type="adaptive_bt::nodelets::ExecutorNodelet" base_class_type="nodelet::Nodelet">
    <description>Runs behavior trees with adaptive tasks on the robot: RunTask goals, ticks on joint states, the heartbeat, status topics.</description>
  </class>
  <class name="adaptive_bt/TfDeviceStateProvider" type="adaptive_bt::nodelets::TfDeviceStateProvider" base_class_type="adaptive_bt::ResourceProvider">
    <description>A valve's handle angle from the hardware nodelet's tf frame, as the executor's DeviceStateSource.</description>
  </class>
  <class name="adaptive_bt/WristDeviceStateProvider" type="adaptive_bt::nodelets::WristDeviceStateProvider" base_class_type="adaptive_bt::ResourceProvider">
    <description>A valve's unwrapped rotation measured through the grasped wrist (joint states and the gripper), as the executor's DeviceStateSource.</description>
  </class>
</library>
</class_libraries>
