# The running tree's node statuses by path (~tree_state), published when one changed after a
# tick (a node that completed and was reset within the tick shows what it returned).
uint8 IDLE=0
uint8 RUNNING=1
uint8 SUCCESS=2
uint8 FAILURE=3
uint8 SKIPPED=4
time stamp                   # ROS time of the tick
string goal_id
string tree
string[] paths               # TreeNode::fullPath(), parents before children
uint8[] statuses             # one per path
