<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- An adaptive task with scripted stand-in strategies, runnable without a robot:
         build/bin/bt_run trees/examples/adaptive_task.xml          (events on stderr)
         build/bin/bt_run --expand trees/examples/adaptive_task.xml (the engine tree)
       The fast strategy fails its first attempt (a counted failure) and succeeds on the
       re-attempt; with no recorded data the selector uses the nominal durations, so it picks
       the fast one both times. The task has no task conditions, so it is complete when its
       strategy succeeds (like placing an object). -->
  <BehaviorTree ID="Main">
    <Sequence>
      <TestAction name="WalkToDevice" script="R,S"/>
      <AdaptiveTask name="demo" max_attempts="3">
        <Selector name="selector" type="adaptive_bt/CostMinimizingSelector"/>
        <Strategy name="fast" type="adaptive_bt/SubtreeStrategy" tree="FastStrategy"
                  nominal_attempt_duration_s="4" nominal_progress_per_attempt="1"/>
        <Strategy name="careful" type="adaptive_bt/SubtreeStrategy" tree="CarefulStrategy"
                  nominal_attempt_duration_s="12" nominal_progress_per_attempt="1"/>
        <Setup><TestAction name="ViewDevice" script="S"/></Setup>
        <Recovery><TestAction name="Retract" script="R,S"/></Recovery>
      </AdaptiveTask>
      <TestAction name="WalkAway" script="S"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="FastStrategy">
    <TestAction name="FastTwist" script="R,F,R,S"/>
  </BehaviorTree>
  <BehaviorTree ID="CarefulStrategy">
    <TestAction name="CarefulTwist" script="R,R,R,S"/>
  </BehaviorTree>
</root>
