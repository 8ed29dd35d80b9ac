<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <ScriptCondition code="go"/>
      <TestAction name="A" script="R"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
