<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <AttemptLoop task="tighten" max_attempts="3" name="tighten">
      <Sequence name="tighten.Attempt">
        <View/>
        <SelectStrategy task="tighten" strategy="{tighten_strategy}" parameter="{tighten_parameter}"/>
        <Fallback>
          <Sequence name="tighten.RunAndExit">
            <ReactiveFallback name="tighten.ConditionMonitor">
              <ReactiveSequence name="tighten.TaskConditions">
                <CheckCondition task="tighten" condition="tight"/>
                <MarkTaskDone task="tighten"/>
              </ReactiveSequence>
              <ReactiveSequence name="tighten.GuardedStrategy">
                <ReactiveSequence name="tighten.StrategyConditions">
                  <RecordAttemptSample task="tighten"/>
                  <CheckCondition task="tighten" condition="effort"/>
                  <ReactiveSequence name="low.Conditions" _successIf="tighten_strategy != 'low'">
                    <CheckCondition task="tighten" condition="low.pose_limit"/>
                  </ReactiveSequence>
                  <ReactiveSequence name="high.Conditions" _successIf="tighten_strategy != 'high'">
                    <CheckCondition task="tighten" condition="shared"/>
                  </ReactiveSequence>
                </ReactiveSequence>
                <Sequence name="tighten.StrategyDatabase">
                  <StrategyGuard task="tighten" strategy="low">
                    <SubTree ID="Strategy.low" _successIf="tighten_strategy != 'low'" strategy="low" parameter="{tighten_parameter}"/>
                  </StrategyGuard>
                  <StrategyGuard task="tighten" strategy="high">
                    <SubTree ID="Strategy.high" _successIf="tighten_strategy != 'high'" strategy="high" parameter="{tighten_parameter}"/>
                  </StrategyGuard>
                </Sequence>
              </ReactiveSequence>
            </ReactiveFallback>
            <Retract/>
            <CheckTaskDone task="tighten"/>
          </Sequence>
          <ForceFailure name="tighten.Recovery">
            <TaskRecovery task="tighten">
              <Sequence>
                <Open/>
                <Retract/>
              </Sequence>
            </TaskRecovery>
          </ForceFailure>
        </Fallback>
      </Sequence>
    </AttemptLoop>
  </BehaviorTree>
</root>
