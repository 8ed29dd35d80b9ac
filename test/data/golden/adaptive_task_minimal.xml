<AttemptLoop task="place" max_attempts="5" name="place">
  <Sequence name="place.Attempt">
    <SelectStrategy task="place" strategy="{place_strategy}" parameter="{place_parameter}"/>
    <Fallback>
      <Sequence name="place.RunAndExit">
        <ReactiveSequence name="place.GuardedStrategy">
          <ReactiveSequence name="place.StrategyConditions">
            <RecordAttemptSample task="place"/>
          </ReactiveSequence>
          <Sequence name="place.StrategyDatabase">
            <StrategyGuard task="place" strategy="put">
              <SubTree ID="PutDown" _successIf="place_strategy != 'put'" strategy="put" parameter="{place_parameter}"/>
            </StrategyGuard>
          </Sequence>
        </ReactiveSequence>
        <CheckTaskDone task="place"/>
      </Sequence>
      <ForceFailure name="place.Recovery">
        <TaskRecovery task="place">
          <AlwaysSuccess/>
        </TaskRecovery>
      </ForceFailure>
    </Fallback>
  </Sequence>
</AttemptLoop>
