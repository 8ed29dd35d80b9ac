<root BTCPP_format="4" main_tree_to_execute="Press">
  <!-- An integrator's strategy and condition (test/test_plugins) on the integrator's own kind of
       resource, a SimulatedForceSensor that the executor's ~resource_providers adds. The
       strategy presses 0.5 mm deeper per tick and gives up at 6 mm; the condition wants 10 N.
       The stiffness is the provider's parameter (executor_plugins.test: 3 N/mm, so the force
       is reached at 3.5 mm): with no provider the tree does not load, and with a stiffness
       other than the one configured the force comes at another depth, or not at all. -->
  <BehaviorTree ID="Press">
    <AdaptiveTask name="press_task" max_attempts="2">
      <Selector name="selector" type="adaptive_bt/FixedOrderSelector"/>
      <Strategy name="press" type="adaptive_bt_test_plugins/PressStrategy" step_mm="0.5" max_depth_mm="6"/>
      <TaskCondition name="force_reached" type="adaptive_bt_test_plugins/ForceReachedCondition" target_n="10"/>
    </AdaptiveTask>
  </BehaviorTree>
</root>
