<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveFallback>
      <TestCondition name="Done" script="F,F,F,S"/>
      <SequenceWithMemory>
        <TestAction name="A" script="S"/>
        <TestAction name="B" script="R,S"/>
        <TestAction name="C" script="R"/>
      </SequenceWithMemory>
    </ReactiveFallback>
  </BehaviorTree>
</root>
