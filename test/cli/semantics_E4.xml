<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Parallel success_count="1" failure_count="3">
      <TestAction name="A" script="R,R,S"/>
      <TestAction name="B" script="R"/>
      <TestAction name="C" script="R,F"/>
    </Parallel>
  </BehaviorTree>
</root>
