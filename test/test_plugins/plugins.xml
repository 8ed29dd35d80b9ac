<library path="lib/libadaptive_bt_test_plugins">
  <class name="adaptive_bt_test_plugins/CounterNodes" type="adaptive_bt_test_plugins::CounterNodes" base_class_type="adaptive_bt::NodeLibrary">
    <description>Increment and IsAtLeast: a counter on the blackboard.</description>
  </class>
  <class name="adaptive_bt_test_plugins/CountingStrategy" type="adaptive_bt_test_plugins::CountingStrategy" base_class_type="adaptive_bt::Strategy">
    <description>A strategy that succeeds after a number of ticks.</description>
  </class>
  <class name="adaptive_bt_test_plugins/AfterNChecksCondition" type="adaptive_bt_test_plugins::AfterNChecksCondition" base_class_type="adaptive_bt::Condition">
    <description>A task condition satisfied from its n-th check on.</description>
  </class>
  <class name="adaptive_bt_test_plugins/SimulatedForceSensorProvider" type="adaptive_bt_test_plugins::SimulatedForceSensorProvider" base_class_type="adaptive_bt::ResourceProvider">
    <description>An integrator's new kind of resource for the executor: a force sensor on a spring contact whose stiffness is the parameter ~NAME/stiffness_n_per_mm.</description>
  </class>
  <class name="adaptive_bt_test_plugins/PressStrategy" type="adaptive_bt_test_plugins::PressStrategy" base_class_type="adaptive_bt::Strategy">
    <description>A strategy that presses a tool into the contact of the SimulatedForceSensor, step by step.</description>
  </class>
  <class name="adaptive_bt_test_plugins/ForceReachedCondition" type="adaptive_bt_test_plugins::ForceReachedCondition" base_class_type="adaptive_bt::Condition">
    <description>A task condition satisfied once the SimulatedForceSensor reads at least target_n.</description>
  </class>
  <class name="adaptive_bt_test_plugins/ScriptedHardware" type="adaptive_bt_test_plugins::ScriptedHardware" base_class_type="adaptive_bt::Hardware">
    <description>A kinematic robot for the hardware nodelet's tests whose calls throw on demand.</description>
  </class>
</library>
