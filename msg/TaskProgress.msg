# One adaptive task of a running RunTask goal (its feedback, and part of ~status).
string task
bool started                 # a trial of it began during the goal
bool running
int32 attempt                # 1-based number of the attempt under way or last made; 0: none yet
int32 counted_attempts
string strategy              # the strategy of that attempt ("" when none was selected)
float64 parameter            # its continuous parameter (0 when it has none)
string explanation           # the selector's reason for the choice, or why nothing was feasible
# The last attempt that ended (kept when the next one starts, often in the same tick).
int32 ended_attempt          # its 1-based number; 0 before the first ended
string ended_outcome         # task_complete, condition_fired, strategy_finished, strategy_failed, halted
string ended_by              # the condition (or plugin) that ended it ("" none): the condition that fired
string end_reason            # how it ended, in words
string stop_reason           # "" unless a stop was requested (the goal's cancel)
