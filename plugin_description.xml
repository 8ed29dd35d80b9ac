<!-- The plugins shipped with adaptive_bt: the one list. Lookup names are adaptive_bt/<ClassName>;
     each class is declared in adaptive_bt/<namespace>/<snake_case_name>.h. The build generates
     from this file each library's pluginlib exports and the in-process registry of
     addShippedPlugins() (cmake/generate_plugin_sources.py), so nothing else lists them. -->
<class_libraries>
<library path="lib/libadaptive_bt_selectors">
  <class name="adaptive_bt/CostMinimizingSelector" type="adaptive_bt::selectors::CostMinimizingSelector" base_class_type="adaptive_bt::StrategySelector">
    <description>Selects the strategy with the least estimated time to finish among those recorded efforts show to be safe.</description>
  </class>
  <class name="adaptive_bt/FixedOrderSelector" type="adaptive_bt::selectors::FixedOrderSelector" base_class_type="adaptive_bt::StrategySelector">
    <description>Selects the first strategy in a fixed order not ruled out in the trial, like a Fallback.</description>
  </class>
</library>
<library path="lib/libadaptive_bt_estimators">
  <class name="adaptive_bt/ValveRotationEstimator" type="adaptive_bt::estimators::ValveRotationEstimator" base_class_type="adaptive_bt::TaskStateEstimator">
    <description>Estimates a valve's rotation away from tight, shifting a tightening trial so tight reads 0.</description>
  </class>
  <class name="adaptive_bt/ButtonStateEstimator" type="adaptive_bt::estimators::ButtonStateEstimator" base_class_type="adaptive_bt::TaskStateEstimator">
    <description>Reports a latching button as on (1) or off (0).</description>
  </class>
  <class name="adaptive_bt/ObjectWeightEstimator" type="adaptive_bt::estimators::ObjectWeightEstimator" base_class_type="adaptive_bt::TaskStateEstimator">
    <description>Estimates an object's load from the joint-effort change when lifting it.</description>
  </class>
</library>
<library path="lib/libadaptive_bt_conditions">
  <class name="adaptive_bt/EffortLimitCondition" type="adaptive_bt::conditions::EffortLimitCondition" base_class_type="adaptive_bt::Condition">
    <description>Fails when a joint effort exceeds the running strategy's safe limit or the joint state is stale.</description>
  </class>
  <class name="adaptive_bt/EffortSignatureCondition" type="adaptive_bt::conditions::EffortSignatureCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: a joint effort held at or above a threshold (e.g. a tightened valve).</description>
  </class>
  <class name="adaptive_bt/SensorHealthCondition" type="adaptive_bt::conditions::SensorHealthCondition" base_class_type="adaptive_bt::Condition">
    <description>Fail-safe: fires as a sensor fault when the joint state is missing, stale, not a number or out of the sensor's range.</description>
  </class>
  <class name="adaptive_bt/GripperFirmCondition" type="adaptive_bt::conditions::GripperFirmCondition" base_class_type="adaptive_bt::Condition">
    <description>Task condition: the gripper holds an object firmly (its effort at or above a threshold with the jaw stopped short of closed).</description>
  </class>
  <class name="adaptive_bt/GripperSpikeCondition" type="adaptive_bt::conditions::GripperSpikeCondition" base_class_type="adaptive_bt::Condition">
    <description>Fires on a spike in gripper effort near the running strategy's grip limit for a fragile item.</description>
  </class>
  <class name="adaptive_bt/ObjectSlipCondition" type="adaptive_bt::conditions::ObjectSlipCondition" base_class_type="adaptive_bt::Condition">
    <description>Fires when the held object slips, from the gripper's measured position and effort.</description>
  </class>
</library>
<library path="lib/libadaptive_bt_strategies">
  <class name="adaptive_bt/SubtreeStrategy" type="adaptive_bt::strategies::SubtreeStrategy" base_class_type="adaptive_bt::Strategy">
    <description>A strategy whose subtree is a BehaviorTree of the document, built from registered node types.</description>
  </class>
  <class name="adaptive_bt/JointTwistStrategy" type="adaptive_bt::strategies::JointTwistStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Twists a grasped device by turning one arm joint through a bounded angle at a set speed.</description>
  </class>
  <class name="adaptive_bt/ItemGraspStrategy" type="adaptive_bt::strategies::ItemGraspStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Perceives a grocery item, approaches and grasps it, closing until firm within the item's grip limit.</description>
  </class>
  <class name="adaptive_bt/ItemPlaceStrategy" type="adaptive_bt::strategies::ItemPlaceStrategy" base_class_type="adaptive_bt::Strategy">
    <description>Carries a held item to the basket at a selected speed factor, releases it and retracts; lifts and weighs it first.</description>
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
