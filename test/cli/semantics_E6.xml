<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n:=0"/>
      <TestAction name="A" script="F" _successIf="n==0" _onSuccess="n:=5"/>
      <TestAction name="B" script="S" _failureIf="n==5"/>
    </Sequence>
  </BehaviorTree>
</root>
