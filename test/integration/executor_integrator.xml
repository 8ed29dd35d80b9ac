<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- An integrator's node library, strategy and condition (test/test_plugins), loaded by the
       executor by lookup name from its ~plugins. -->
  <BehaviorTree ID="Main">
    <Sequence>
      <adaptive_bt_test_plugins.Increment key="{count}"/>
      <AdaptiveTask name="count_task" max_attempts="3">
        <Selector name="selector" type="adaptive_bt/FixedOrderSelector"/>
        <Strategy name="counting" type="adaptive_bt_test_plugins/CountingStrategy" ticks="20"/>
        <TaskCondition name="after_checks" type="adaptive_bt_test_plugins/AfterNChecksCondition" after="10"/>
      </AdaptiveTask>
      <adaptive_bt_test_plugins.IsAtLeast key="{count}" value="{expected}"/>
    </Sequence>
  </BehaviorTree>
</root>
