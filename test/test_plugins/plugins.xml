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
  <class name="adaptive_bt_test_plugins/ScriptedHardware" type="adaptive_bt_test_plugins::ScriptedHardware" base_class_type="adaptive_bt::Hardware">
    <description>A kinematic robot for the hardware nodelet's tests whose calls throw on demand.</description>
  </class>
</library>
