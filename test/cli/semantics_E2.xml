<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="3">
      <TestAction name="A" script="R,F,R,S"/>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
