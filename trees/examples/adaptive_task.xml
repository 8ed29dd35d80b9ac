<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- An adaptive task with scripted stand-in strategies, runnable without a robot:
         build/bin/bt_run trees/examples/adaptive_task.xml    (events on stderr; its expand
       option prints the engine tree: docs/adaptive.md. No two dashes in an XML comment.)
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

  <TreeNodesModel>
    <Control ID="AdaptiveTask">
      <input_port name="max_attempts" type="int" default="5">counted attempts allowed</input_port>
      <input_port name="max_total_attempts" type="int">all attempts, counted or not (a guard against endless regrasps); default 20 × max_attempts</input_port>
      <input_port name="state_window" type="std::string" default="0;0">s_L;s_U: the selector's window s_L &lt;= s' - s &lt;= s_U, in task-state units</input_port>
      <input_port name="state_bin_width" type="double" default="0.05">resolution of the recorded effort summaries, in task-state units</input_port>
      <input_port name="sensor_timeout_s" type="double" default="2">how long the next attempt waits after a sensor fault before the task fails (s)</input_port>
      <input_port name="selector" type="std::string">name of a selector made earlier, instead of a &lt;Selector&gt; child</input_port>
      <input_port name="estimator" type="std::string">name of an estimator made earlier, instead of an &lt;Estimator&gt; child</input_port>
    </Control>
    <Decorator ID="Recovery">runs after a failed attempt (and after a stop)</Decorator>
    <Action ID="Selector">
      <input_port name="type" type="std::string">lookup name of the selector's class (e.g. adaptive_bt/CostMinimizingSelector); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="speed_alphas" type="std::vector&lt;double&gt;">adaptive_bt/CostMinimizingSelector: α_i &gt;= 0, in the order of the estimator's effort changes: a continuous strategy gets a = clamp(max(a_L, 1 − Σ α_i |ΔT_i|)) (the appendix's a_H(s)); empty: a = 1 clamped to its range</input_port>
      <input_port name="order" type="std::vector&lt;std::string&gt;">adaptive_bt/FixedOrderSelector: strategy names in the order they are tried, e.g. &quot;low_torque;high_torque&quot;; empty: the order of the &lt;Strategy&gt; elements</input_port>
    </Action>
    <Decorator ID="Setup">runs at the start of each attempt, before the strategy is selected</Decorator>
    <Action ID="Strategy">
      <input_port name="type" type="std::string">lookup name of the strategy's class (e.g. adaptive_bt/JointTwistStrategy); absent: the instance of that name made earlier (by the host or another element)</input_port>
      <input_port name="joints" type="std::vector&lt;std::string&gt;">joints with a safe effort limit, e.g. &quot;joint2;joint6&quot; [every strategy]</input_port>
      <input_port name="effort_limits_nm" type="std::vector&lt;double&gt;">safe effort limit of each of 'joints' (N·m), positive [every strategy]</input_port>
      <input_port name="nominal_attempt_duration_s" type="double">the selector's duration of one attempt before any is recorded (s) (default 10) [every strategy]</input_port>
      <input_port name="nominal_progress_per_attempt" type="double">the selector's task-state change of one attempt before any is recorded (default 1) [every strategy]</input_port>
      <input_port name="nominal_overhead_s" type="double">approach, grasp and retract: what a switch to this strategy costs (s) (default 5) [every strategy]</input_port>
      <input_port name="parameter_name" type="std::string">name of the parameter the selector chooses (default speed_factor) [every strategy]</input_port>
      <input_port name="parameter_min" type="double">lower end of a continuous parameter (&gt; 0); absent: the parameter is fixed [every strategy]</input_port>
      <input_port name="parameter_max" type="double">upper end of a continuous parameter (&gt;= parameter_min) (default 1) [every strategy]</input_port>
      <input_port name="joint" type="std::string">adaptive_bt/JointTwistStrategy: the arm joint that twists, e.g. joint6 (required)</input_port>
      <input_port name="direction" type="double">adaptive_bt/JointTwistStrategy: +1 or -1: the joint's direction of turning (default 1)</input_port>
      <input_port name="twist_rad" type="double">adaptive_bt/JointTwistStrategy: angle turned per attempt (rad, positive) (default 0.5)</input_port>
      <input_port name="speed_rad_s" type="double">adaptive_bt/JointTwistStrategy: joint speed while twisting (rad/s, positive) (default 0.5)</input_port>
      <input_port name="wind_speed_rad_s" type="double">adaptive_bt/JointTwistStrategy: joint speed winding back during a regrasp (rad/s); default: speed_rad_s</input_port>
      <input_port name="limit_margin_rad" type="double">adaptive_bt/JointTwistStrategy: distance kept from the joint's range limit; a regrasp comes first (rad, &gt;= 0) (default 0.1)</input_port>
      <input_port name="grip_effort_nm" type="double">adaptive_bt/JointTwistStrategy: gripper effort closing on the handle (N·m, positive) (default 10)</input_port>
      <input_port name="device" type="std::string">adaptive_bt/JointTwistStrategy: device to perceive and grasp (e.g. needle_valve); empty: no approach, the handle is held already</input_port>
      <input_port name="approach_offset_m" type="double">adaptive_bt/JointTwistStrategy: distance in front of the handle where the approach ends (m, positive) (default 0.08)</input_port>
      <input_port name="approach_speed_factor" type="double">adaptive_bt/JointTwistStrategy: speed factor of the planned approach (0, 1] (default 0.2)</input_port>
      <input_port name="grasp_speed_m_s" type="double">adaptive_bt/JointTwistStrategy: speed of the straight grasp motion (m/s, positive) (default 0.03)</input_port>
      <input_port name="min_perception_quality" type="double">adaptive_bt/JointTwistStrategy: lowest perception quality accepted [0, 1] (default 0.2)</input_port>
      <input_port name="handle_symmetry_rad" type="double">adaptive_bt/JointTwistStrategy: the handle's rotational symmetry when perception does not give it (rad, positive) (default 3.14159)</input_port>
      <input_port name="tree" type="std::string">adaptive_bt/SubtreeStrategy: ID of the &lt;BehaviorTree&gt; of the document that is the strategy (required)</input_port>
    </Action>
    <Action ID="TestAction">
      <input_port name="script" type="std::string">statuses returned tick by tick: S, F, R</input_port>
    </Action>
  </TreeNodesModel>
</root>
