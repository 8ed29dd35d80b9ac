<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Repeat num_cycles="2">
      <TestAction name="A" script="S"/>
    </Repeat>
  </BehaviorTree>
</root>
