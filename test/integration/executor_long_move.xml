<root BTCPP_format="4" main_tree_to_execute="LongMove">
  <!-- One long arm motion to {target} ("q1;...;q6", rad) in {duration_s}: the executor's
       heartbeat test kills the executor while it runs. -->
  <BehaviorTree ID="LongMove">
    <adaptive_bt.MoveArmToJoints positions="{target}" duration_s="{duration_s}"/>
  </BehaviorTree>
</root>
