# One adaptive task of a running RunTask goal (its feedback, and part of ~status).
string task
bool started                 # a trial of it began during the goal
bool running
int32 attempt                # 1-based number of the attempt under way or last made; 0: none yet
int32 counted_attempts
string strategy              # the strategy of that attempt ("" when none was selected)
float64 parameter            # its continuous parameter (0 when it has none)
string explanation           # the selector's reason for the choice, or why nothing was feasible
string ended_by              # the condition (or plugin) that ended the last attempt ("" none)
string end_reason            # how the last attempt ended, in words
