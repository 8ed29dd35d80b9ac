#!/usr/bin/env bash
# The include rules of docs/architecture.md, checked on the sources: each library may include
# only what sits below it. usage: layering_test.sh SOURCE_DIR
set -u
SRC=$1
failures=0

# forbid NAME DIRS -- REGEX: no file under DIRS may include a header matching REGEX.
forbid() {
  local name=$1 regex=$2
  shift 2
  local hits
  hits=$(cd "$SRC" && grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($regex)" "$@" --include='*.h' --include='*.cpp' 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "FAIL $name:"; echo "$hits" | head -10
    failures=$((failures+1))
  fi
}

ROS='ros/|pluginlib/|nodelet/|actionlib/|tf2|sensor_msgs/|std_msgs/|geometry_msgs/|rosgraph_msgs/|adaptive_bt/[A-Z][A-Za-z]*(Action|Goal|Result|Feedback)?\.h'
HEAVY='opencv2/|apriltag/'
SHIPPED='adaptive_bt/(selectors|estimators|conditions|strategies)/|adaptive_bt/test_leaves_library\.h|adaptive_bt/shipped_plugins\.h'

forbid "core is ROS-free and stands alone" "$ROS|adaptive_bt/(sim|lockstep|runtime|selectors|estimators|conditions|strategies)/|adaptive_bt/(adaptive_runtime|strategy|condition|plugin_base|plugin_catalog|robot_resources)\.h" core
forbid "the simulator is ROS-free and knows nothing of the plugin API" "$ROS|adaptive_bt/(core|experience|lockstep|runtime|perception|sim_camera)/|adaptive_bt/[a-z_]+\.h" sim/include sim/src
forbid "the simulator itself has no OpenCV or apriltag (the camera library beside it does)" "$HEAVY" sim/include sim/src
forbid "the plugin API includes no shipped plugin, simulator or ROS" "$ROS|$SHIPPED|adaptive_bt/(sim|sim_camera|lockstep|perception)/" plugins/include
forbid "the runtime includes no shipped plugin, simulator or ROS" "$ROS|$SHIPPED|adaptive_bt/(sim|sim_camera|lockstep|perception)/" plugins/src/runtime
forbid "plugin classes are ROS-free and stand on the API alone" "$ROS|adaptive_bt/(sim|lockstep|runtime|planning|perception|sim_camera)/|adaptive_bt/(shipped_plugins|adaptive_runtime|runtime_event)\.h|\.\./" plugins/selectors plugins/estimators plugins/test_leaves plugins/robot_actions conditions strategies
forbid "the robot actions use the robot interfaces, not the runtime" "adaptive_bt/(runtime|executor)/|adaptive_bt/adaptive_runtime\.h" plugins/robot_actions
forbid "the executor core is ROS-free and names no shipped plugin, simulator or lockstep resource" "$ROS|$SHIPPED|adaptive_bt/(sim|sim_camera|lockstep|perception|planning|robot_actions)/" plugins/src/executor
forbid "the ROS executor uses the runtime's public API, no shipped plugin" "$SHIPPED|adaptive_bt/robot_actions/|adaptive_bt/runtime/|task_run\.h|plugin_instances\.h|adaptive_bt/lockstep/" nodelets/executor
forbid "the lockstep host names no shipped plugin and no ROS" "$ROS|$SHIPPED" sim/lockstep
forbid "the planning library is ROS-free and stands on the API and the simulator's models" "$ROS|$SHIPPED|adaptive_bt/(lockstep|runtime)/|adaptive_bt/(adaptive_runtime|strategy|condition|plugin_base|plugin_catalog|robot_resources)\.h" planning
forbid "OMPL and FCL are private to the planning library" "ompl/|fcl/" core sim plugins conditions strategies nodelets tools planning/include sim/lockstep
only_in() {  # only_in NAME REGEX FILE: of the planning sources, only FILE may include REGEX
  local name=$1 regex=$2 file=$3 hits
  hits=$(cd "$SRC" && grep -rlE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($regex)" planning --include='*.h' --include='*.cpp' | grep -v "^$file\$")
  if [ -n "$hits" ]; then echo "FAIL $name:"; echo "$hits"; failures=$((failures+1)); fi
}
only_in "OMPL is included by joint_space_planner.cpp alone" "ompl/" planning/src/joint_space_planner.cpp
only_in "FCL is included by collision_checker.cpp alone" "fcl/" planning/src/collision_checker.cpp
forbid "the loader stands on the API" "$SHIPPED|adaptive_bt/(sim|lockstep)/" plugins/loader
forbid "perception is ROS-free and knows no simulator, runtime or plugin" "$ROS|$SHIPPED|adaptive_bt/(sim|sim_camera|lockstep|runtime|core|experience)/" perception
forbid "the wrist camera is ROS-free, below the lockstep host and the runtime" "$ROS|$SHIPPED|adaptive_bt/(lockstep|runtime|core|experience)/" sim/camera
forbid "the device nodelets (hardware, perception, planning, their clients) include no runtime, no shipped plugin, no OpenCV or apriltag" "$SHIPPED|$HEAVY|adaptive_bt/runtime/|adaptive_bt/adaptive_runtime\.h" nodelets/hardware nodelets/perception nodelets/planning nodelets/clients
forbid "the perception and planning nodelets need no lockstep host" "adaptive_bt/lockstep/" nodelets/perception nodelets/planning
forbid "the executor nodelet includes no OpenCV or apriltag" "$HEAVY" nodelets/executor
forbid "the ROS robot interfaces stand on the API, ROS and the planner's request check alone" "$SHIPPED|adaptive_bt/(sim|sim_camera|lockstep|runtime|perception|core|experience)/" nodelets/clients
# Of the planning library, the ROS clients include the request check alone (no collision model).
clients_planning=$(cd "$SRC" && grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]adaptive_bt/planning/" nodelets/clients --include='*.h' --include='*.cpp' | grep -v 'adaptive_bt/planning/request_validation\.h')
if [ -n "$clients_planning" ]; then
  echo "FAIL the ROS clients include only planning/request_validation.h of the planning library:"; echo "$clients_planning" | head -10
  failures=$((failures+1))
fi

# only_api_header NAME DIRS: of the plugin API's top-level headers, files under DIRS include
# perception.h alone (the robot interface's types), no base class or registry.
only_api_header() {
  local name=$1
  shift
  local hits
  hits=$(cd "$SRC" && grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]adaptive_bt/[a-z_]+\.h" "$@" --include='*.h' --include='*.cpp' 2>/dev/null | grep -v 'adaptive_bt/perception\.h')
  if [ -n "$hits" ]; then
    echo "FAIL $name:"; echo "$hits" | head -10
    failures=$((failures+1))
  fi
}
only_api_header "perception and the camera use only the API's perception types" perception sim/camera

# The message adaptive_bt/RuntimeEvent and the runtime's struct adaptive_bt::RuntimeEvent share
# a name: a file that includes the message includes none of the headers that declare the struct.
event_clash=$(cd "$SRC" && grep -rlE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]adaptive_bt/RuntimeEvent\.h" --include='*.h' --include='*.cpp' nodelets tools test 2>/dev/null |
  xargs -r grep -lE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"](adaptive_bt/(runtime_event|adaptive_runtime|executor/task_executor|lockstep/lockstep_host)\.h|executor_host\.h)")
if [ -n "$event_clash" ]; then
  echo "FAIL a file that includes the RuntimeEvent message includes the runtime's headers too:"; echo "$event_clash"
  failures=$((failures+1))
fi

# OpenCV and apriltag stay inside .cpp files (compile time, and no user inherits them).
heavy_in_headers=$(cd "$SRC" && grep -rlnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($HEAVY)" --include='*.h' core plugins conditions strategies sim perception nodelets tools 2>/dev/null)
if [ -n "$heavy_in_headers" ]; then
  echo "FAIL OpenCV and apriltag are included only by .cpp files:"; echo "$heavy_in_headers" | head -10
  failures=$((failures+1))
fi

echo "layering_test: $failures rule(s) broken"
[ "$failures" = 0 ]
