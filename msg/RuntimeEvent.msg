# An event of the adaptive runtime (~events), as it happens (docs/adaptive.md, "Events").
time stamp                   # ROS time when it was published
string goal_id               # the RunTask goal it belongs to ("" outside a goal)
string type                  # task_started, strategy_selected, selection_failed, attempt_ended,
                             # task_ended, plugin_error, stop_requested, node_failed
string task
float64 time_s               # the tree's clock
int32 attempt                # 0-based attempt index
int32 counted_attempts
string strategy              # strategy_selected, attempt_ended
float64 parameter
string outcome               # attempt_ended: task_complete, condition_fired, ...
string ended_by              # attempt_ended: the condition that ended it
string reason                # why (the selector's reason, the attempt's, the task's exit reason)
string plugin                # plugin_error: which plugin (or node); node_failed: which node
bool success                 # task_ended
string json                  # the whole event as one line of JSON (the selector's assessments too)
