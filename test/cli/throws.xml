<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <TestAction name="A" script="S"/>
      <ScriptCondition code="undefined_variable == 1"/>
    </Sequence>
  </BehaviorTree>
</root>
