<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="strategy:=2"/>
      <Precondition if="strategy==1" else="SUCCESS"> <TestAction name="S1" script="S"/> </Precondition>
      <Precondition if="strategy==2" else="SUCCESS"> <TestAction name="S2" script="R,S"/> </Precondition>
    </Sequence>
  </BehaviorTree>
</root>
