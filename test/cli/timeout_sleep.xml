<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Timeout msec="100">
      <TestAction name="A" script="R"/>
    </Timeout>
  </BehaviorTree>
</root>
