<root BTCPP_format="4" main_tree_to_execute="Main">
  <!-- The shape of an adaptive task's condition monitor, with scripted leaves: the task
       condition is checked on every tick while the strategy runs; when the safety condition
       fails, the running strategy is halted in the same tick and the recovery runs before the
       next attempt. -->
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_attempts="3">
      <Fallback>
        <ReactiveFallback name="monitor">
          <TestCondition name="TaskDone" script="F,F,F,F,F,F,S"/>
          <ReactiveSequence>
            <TestCondition name="EffortSafe" script="S,S,F,S"/>
            <TestAction name="Strategy" script="R"/>
          </ReactiveSequence>
        </ReactiveFallback>
        <ForceFailure>
          <TestAction name="Recovery" script="S"/>
        </ForceFailure>
      </Fallback>
    </RetryUntilSuccessful>
  </BehaviorTree>

  <TreeNodesModel>
    <Action ID="TestAction">
      <input_port name="script" type="std::string">statuses returned tick by tick: S, F, R</input_port>
    </Action>
    <Condition ID="TestCondition">
      <input_port name="script" type="std::string">statuses returned tick by tick: S, F</input_port>
    </Condition>
  </TreeNodesModel>
</root>
