<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- Groceries packing (paper §VI and the appendix): a plastic bottle, a juice box, an orange and
       a toy banana go into the basket in the order the user gives: the four attributes of the
       PackGroceries call in Main (edit them, or call PackGroceries from a tree of your own).
       For each item, in turn, the root blackboard's `item` names it and two adaptive tasks run in
       sequence:
       - grasp: one strategy (ItemGraspStrategy: view the table, perceive the item by its tag,
         plan the approach, grasp from above, close with a rising effort up to the item's safe
         grip). Done when the gripper holds it firmly (GripperFirmCondition); a spike of gripper
         effort near a fragile item's grip limit preempts it (GripperSpikeCondition).
       - place: a continuous set of strategies, the speed factor a in [a_L, a_H(s)]
         (ItemPlaceStrategy; a_L = parameter_min). The Setup lifts the item and records the
         efforts after lifting; ObjectWeightEstimator gives T_obj - T_pre, and the selector's
         a_H(s) = 1 - sum(alpha_i |dT_i|) falls with the estimated weight. Preempted when the item
         slips (ObjectSlipCondition, from the gripper's position and effort).
       A place that is preempted or fails (max_attempts 1) makes the RetryUntilSuccessful go back
       to the grasp of the same item: a held item is then held again at its safe grip, a lost
       one is grasped anew. docs/tasks.md ("groceries_packing") gives every parameter's source.
       Needs JointStateSource, ArmMotion, GripperControl, DevicePerception, MotionPlanner and
       EffortSnapshots: in lockstep with build/bin/sim_demo and the task groceries_packing (docs/tasks.md gives the command). -->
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
                <Selector name="grasp_selector" type="adaptive_bt/CostMinimizingSelector"/>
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
                <Selector name="place_selector" type="adaptive_bt/CostMinimizingSelector"
                          speed_alphas="0.041;0.041;0.041;0.041;0.041;0.041"/>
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
