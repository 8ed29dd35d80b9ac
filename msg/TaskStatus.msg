# The executor's status topic (~status): one message per adaptive task of the running goal,
# when its progress changes and at ~status_rate_hz while it runs (for the headroom).
time stamp                   # ROS time
string goal_id               # the RunTask goal's actionlib id
string tree
adaptive_bt/TaskProgress progress   # task, attempt, strategy, the selector's explanation, the
                                    # condition that ended the last attempt (ended_by)
adaptive_bt/EffortHeadroom[] headroom  # per limited joint of the running strategy; empty when none runs
