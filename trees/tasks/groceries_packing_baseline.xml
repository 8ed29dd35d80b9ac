<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- The paper's baseline for groceries packing: the same tree as groceries_packing_adaptive.xml
       (read its comment), with adaptive_bt/FixedOrderSelector in place of the cost-minimizing
       one. It can only use the lowest speed factor: a continuous strategy runs at its a_L
       (parameter_min, 0.3) whatever the item weighs. The same monitor, recovery and recording,
       so the experiments get its attempts and samples. Run it with
       build/bin/sim_demo, the task groceries_packing and the baseline option (docs/tasks.md gives the command). -->
  <BehaviorTree ID="Main">
    <SubTree ID="PackGroceries" first="plastic_bottle" second="juice_box" third="orange" fourth="toy_banana"/>
  </BehaviorTree>

  <BehaviorTree ID="PackGroceries">
    <Sequence>
      <Script code="slot := 0"/>
      <Repeat num_cycles="4">
        <Sequence>
          <Script code="@item := slot == 0 ? first : (slot == 1 ? second : (slot == 2 ? third : fourth)); slot += 1"/>
          <RetryUntilSuccessful num_attempts="3">
            <Sequence>
              <AdaptiveTask name="grasp" max_attempts="3">
                <Selector name="grasp_selector" type="adaptive_bt/FixedOrderSelector"/>
                <Strategy name="grasp_item" type="adaptive_bt/ItemGraspStrategy"
                          grip_limits_n="plastic_bottle:60;juice_box:80;orange:30;toy_banana:40"
                          view_q="0;1.153;-1.129;1.083;0;0"
                          joints="joint1;joint2;joint3;joint4;joint5;joint6" effort_limits_nm="15;30;15;15;15;15"
                          nominal_attempt_duration_s="8" nominal_overhead_s="1"/>
                <TaskCondition name="firm_grip" type="adaptive_bt/GripperFirmCondition" firm_effort_nm="0.6"/>
                <StrategyCondition name="grip_spike" type="adaptive_bt/GripperSpikeCondition"/>
                <StrategyCondition name="grasp_effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
              </AdaptiveTask>
              <AdaptiveTask name="place" max_attempts="1">
                <Selector name="place_selector" type="adaptive_bt/FixedOrderSelector"/>
                <Estimator name="weight" type="adaptive_bt/ObjectWeightEstimator"/>
                <Strategy name="carry" type="adaptive_bt/ItemPlaceStrategy"
                          place_position_base="0.25;-0.4;-0.01" slot_step_base="-0.05;0;0" slots="4" carry_height_m="0.1" lift_m="0.08"
                          parameter_name="speed_factor" parameter_min="0.3" parameter_max="1.0"
                          joints="joint1;joint2;joint3;joint4;joint5;joint6" effort_limits_nm="15;30;15;15;15;15"
                          nominal_attempt_duration_s="6" nominal_overhead_s="1"/>
                <StrategyCondition name="slip" type="adaptive_bt/ObjectSlipCondition"/>
                <StrategyCondition name="place_effort_limit" type="adaptive_bt/EffortLimitCondition" stale_after_s="0.25"/>
                <Setup><carry.LiftAndWeigh grasp_position="{@grasp_position}" item="{@item}"/></Setup>
              </AdaptiveTask>
            </Sequence>
          </RetryUntilSuccessful>
        </Sequence>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
