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
  </class>
  <class name="adaptive_bt/TaskGoalReachedCondition" type="adaptive_bt::conditions::TaskGoalReachedCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: the estimated task state has reached its goal (e.g. a valve loosened to the requested angle).</description>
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
  </class>
  <class name="adaptive_bt/SideGraspTwistStrategy" type="adaptive_bt::strategies::SideGraspTwistStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Grasps a valve's handle from the side and turns it with the whole arm about the stem (the paper's high-torque strategy).</description>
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
