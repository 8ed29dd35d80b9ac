<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <TestCondition name="C1" script="S"/>
      <TestCondition name="C2" script="S,S,F"/>
      <Fallback>
        <TestAction name="A" script="F"/>
        <TestAction name="B" script="R"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
