<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">
<AdaptiveTask name="t" max_attempts="2" state_window="-0.1;0.1" max_total_attempts="4">
<Selector name="s" type="adaptive_bt/FixedOrderSelector" order="b;a"/>
<Strategy name="a" type="adaptive_bt/SubtreeStrategy" tree="A" parameter_min="0.2" parameter_max="0.9"/>
<Strategy name="b" type="adaptive_bt/SubtreeStrategy" tree="B" joints="j" effort_limits_nm="3"/>
<Setup><TestAction name="S" script="S,F,S"/></Setup><Exit><AlwaysSuccess/></Exit>
<Recovery><TestAction name="R" script="R,S"/></Recovery>
</AdaptiveTask></BehaviorTree>
<BehaviorTree ID="A"><TestAction name="X" script="R,F"/></BehaviorTree>
<BehaviorTree ID="B"><TestAction name="Y" script="S"/></BehaviorTree></root>
