# One adaptive task in a RunTask result.
string task
bool success
bool stopped                 # ended by the goal's cancel (stop with recovery)
int32 counted_attempts
int32 attempts               # every attempt, counted or not
string exit_reason
