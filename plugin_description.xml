<!-- Plugins shipped with adaptive_bt. Lookup names are adaptive_bt/<ClassName>. -->
<library path="lib/libadaptive_bt_plugins">
  <class name="adaptive_bt/TestLeavesLibrary" type="adaptive_bt::TestLeavesLibrary" base_class_type="adaptive_bt::NodeLibrary">
    <description>The scripted test leaves of bt_run (TestAction, TestCondition, TestHasKey) as a node library.</description>
  </class>
</library>
