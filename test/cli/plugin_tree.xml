<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Repeat num_cycles="3">
        <adaptive_bt_test_plugins.Increment key="{count}"/>
      </Repeat>
      <adaptive_bt_test_plugins.IsAtLeast key="{count}" value="3"/>
      <TestAction name="Done" script="S"/>
    </Sequence>
  </BehaviorTree>
</root>
