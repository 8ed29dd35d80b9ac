<library path="lib/libadaptive_bt_test_plugins">
  <class name="adaptive_bt_test_plugins/CounterNodes" type="adaptive_bt_test_plugins::CounterNodes" base_class_type="adaptive_bt::NodeLibrary">
    <description>Increment and IsAtLeast: a counter on the blackboard.</description>
  </class>
</library>
