# Sourced by tools/run_demo.sh and test/cli/run_demo_ci_test.sh.
#
# processes_of_master URI: prints the pid of every process (but the calling shell's own) whose
# environment has ROS_MASTER_URI=URI: what roslaunch started for that master, whatever the
# process group (roslaunch gives each node a session of its own). Bash builtins only, so the
# scan starts no process carrying that environment itself.
processes_of_master() {
  local uri="$1" env_file pid entry
  for env_file in /proc/[0-9]*/environ; do
    pid=${env_file#/proc/}
    pid=${pid%/environ}
    if [ "$pid" = "$$" ] || [ "$pid" = "$BASHPID" ]; then
      continue
    fi
    # A process that ended meanwhile, or one of another user, cannot be read: not ours.
    {
      while IFS= read -r -d '' entry; do
        if [ "$entry" = "ROS_MASTER_URI=$uri" ]; then
          echo "$pid"
          break
        fi
      done <"$env_file"
    } 2>/dev/null
  done
}
