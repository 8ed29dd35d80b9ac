cmake_minimum_required(VERSION 3.16)
project(adaptive_bt CXX)

# Two ways to build this package:
# - normal (make build): a catkin package with the ROS layers, plugins and rostests;
# - ROS-free (make test-asan, make fuzz): only core/ (and later sim/) with their unit tests,
#   so sanitizer and fuzzing builds do not drag ROS's own leaks and flags in.
option(ADAPTIVE_BT_ROS_FREE_ONLY "Build only the ROS-free libraries and their unit tests" OFF)
option(ADAPTIVE_BT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(ADAPTIVE_BT_BENCH "Build the Google Benchmark programs" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

find_package(tinyxml2 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

find_program(ABT_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ABT_PYTHON3)
  message(FATAL_ERROR "Debian's /usr/bin/python3 is needed to generate the plugin sources (make setup installs it)")
endif()

if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
  find_package(catkin REQUIRED COMPONENTS roscpp pluginlib rostest nodelet actionlib actionlib_msgs
    sensor_msgs std_msgs std_srvs rosgraph_msgs geometry_msgs tf2_ros tf2_eigen tf2_msgs message_generation)
  add_message_files(FILES JointTrajectoryPoint.msg HardwareFault.msg DetectedTag.msg PerceivedDevice.msg
    TaskProgress.msg TaskOutcome.msg EffortHeadroom.msg TaskStatus.msg TreeState.msg RuntimeEvent.msg
    ArmStop.msg ArmStopApplied.msg)
  add_action_files(FILES ExecuteJointTrajectory.action GripperCommand.action NavigateBase.action
    PerceiveDevice.action PlanMotion.action RunTask.action)
  generate_messages(DEPENDENCIES std_msgs actionlib_msgs geometry_msgs)
  # What an integrator's package links: the engine, the experience store and the adaptive
  # runtime (the plugin API is header-only). Plugin libraries are not listed: pluginlib loads and
  # unloads them, so nobody may link them.
  catkin_package(
    INCLUDE_DIRS core/include plugins/include nodelets/executor/include
    LIBRARIES adaptive_bt_core adaptive_bt_experience adaptive_bt_runtime
    # The API's headers (hardware.h, perception.h, motion_planner.h) use Eigen.
    DEPENDS EIGEN3
    CATKIN_DEPENDS roscpp pluginlib nodelet actionlib actionlib_msgs sensor_msgs std_msgs geometry_msgs message_runtime)
  set(ABT_BIN_DIR ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
else()
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/libexec)
  set(ABT_BIN_DIR ${CMAKE_BINARY_DIR}/libexec)
endif()

# The libraries and what each may include are drawn in docs/architecture.md.

#--------------------------------------------------------------------------------------- core
add_library(adaptive_bt_core
  core/src/basic_types.cpp
  core/src/blackboard.cpp
  core/src/builtin_nodes.cpp
  core/src/clock.cpp
  core/src/document_models.cpp
  core/src/factory.cpp
  core/src/script.cpp
  core/src/test_leaves.cpp
  core/src/tree.cpp
  core/src/tree_node.cpp
  core/src/tree_state_observer.cpp
  core/src/xml_document.cpp)
target_include_directories(adaptive_bt_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
  $<INSTALL_INTERFACE:include>)

# The experience store (SQLite stays private to it).
add_library(adaptive_bt_experience
  core/src/experience/attempt_record.cpp
  core/src/experience/sqlite_experience_store.cpp
  core/src/experience/sqlite_schema.cpp)
target_link_libraries(adaptive_bt_experience PUBLIC adaptive_bt_core PRIVATE SQLite::SQLite3)

#-------------------------------------------------------------------------------------- sim
# ROS-free simulator: the Z1 arm, the compliant base, devices, objects, faults.
add_library(adaptive_bt_sim
  sim/src/arm_model.cpp
  sim/src/compliant_base.cpp
  sim/src/device_frame.cpp
  sim/src/estop.cpp
  sim/src/grocery_item.cpp
  sim/src/scene.cpp
  sim/src/simulator.cpp
  sim/src/trajectory_executor.cpp
  sim/src/valve.cpp
  sim/src/wrist_valve_tracker.cpp)
target_include_directories(adaptive_bt_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>)
target_link_libraries(adaptive_bt_sim PUBLIC Eigen3::Eigen PRIVATE ${YAML_CPP_LIBRARIES})

#------------------------------------------------------------------------------- perception
# Tag detection and handle angles, and the synthetic wrist camera beside the simulator: both
# ROS-free, apriltag and OpenCV private to them. Debian's narrow OpenCV packages
# (libopencv-core-dev, libopencv-imgproc-dev) ship no CMake config, so they are found here.
find_package(apriltag REQUIRED)
find_path(ABT_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
find_library(ABT_OPENCV_CORE_LIBRARY opencv_core)
find_library(ABT_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
if(NOT ABT_OPENCV_INCLUDE_DIR OR NOT ABT_OPENCV_CORE_LIBRARY OR NOT ABT_OPENCV_IMGPROC_LIBRARY)
  message(FATAL_ERROR "OpenCV core and imgproc are needed: make setup installs libopencv-core-dev and libopencv-imgproc-dev")
endif()
add_library(abt_opencv INTERFACE)
target_include_directories(abt_opencv SYSTEM INTERFACE ${ABT_OPENCV_INCLUDE_DIR})
target_link_libraries(abt_opencv INTERFACE ${ABT_OPENCV_CORE_LIBRARY} ${ABT_OPENCV_IMGPROC_LIBRARY})

add_library(adaptive_bt_perception
  perception/src/april_tag_detector.cpp
  perception/src/camera_intrinsics.cpp
  perception/src/device_perceiver.cpp
  perception/src/handle_angle_estimator.cpp)
target_include_directories(adaptive_bt_perception PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/perception/include>)
target_link_libraries(adaptive_bt_perception PUBLIC adaptive_bt_api PRIVATE apriltag::apriltag abt_opencv)

add_library(adaptive_bt_sim_camera sim/camera/src/camera_scene.cpp sim/camera/src/scene_perceiver.cpp
  sim/camera/src/wrist_camera_renderer.cpp)
target_include_directories(adaptive_bt_sim_camera PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/camera/include>)
target_link_libraries(adaptive_bt_sim_camera PUBLIC adaptive_bt_sim adaptive_bt_perception PRIVATE apriltag::apriltag abt_opencv)

#-------------------------------------------------------------------- plugin API and runtime
# The plugin API: header-only, on the engine and the experience store's interface only.
add_library(adaptive_bt_api INTERFACE)
target_include_directories(adaptive_bt_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugins/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(adaptive_bt_api INTERFACE adaptive_bt_core adaptive_bt_experience Eigen3::Eigen)

# The adaptive runtime (ROS-free): the <AdaptiveTask> pipeline, its nodes, attempt accounting.
add_library(adaptive_bt_runtime
  plugins/src/runtime/adaptive_runtime.cpp
  plugins/src/runtime/adaptive_task_expansion.cpp
  plugins/src/runtime/adaptive_task_models.cpp
  plugins/src/runtime/adaptive_task_spec.cpp
  plugins/src/runtime/adaptive_task_validation.cpp
  plugins/src/runtime/attempt_ledger.cpp
  plugins/src/runtime/plugin_instances.cpp
  plugins/src/runtime/runtime_event_json.cpp
  plugins/src/runtime/task_run.cpp
  plugins/src/runtime/nodes/attempt_loop_node.cpp
  plugins/src/runtime/nodes/check_condition_node.cpp
  plugins/src/runtime/nodes/check_task_done_node.cpp
  plugins/src/runtime/nodes/mark_task_done_node.cpp
  plugins/src/runtime/nodes/node_binding.cpp
  plugins/src/runtime/nodes/record_attempt_sample_node.cpp
  plugins/src/runtime/nodes/select_strategy_node.cpp
  plugins/src/runtime/nodes/strategy_guard_node.cpp
  plugins/src/runtime/nodes/task_recovery_node.cpp)
target_link_libraries(adaptive_bt_runtime PUBLIC adaptive_bt_api)

# The executor's core (ROS-free): goals on a tree document, cancel as stop with recovery,
# feedback and results; the ROS executor in nodelets/executor/ wraps it.
add_library(adaptive_bt_executor plugins/src/executor/task_executor.cpp)
target_link_libraries(adaptive_bt_executor PUBLIC adaptive_bt_runtime)

#------------------------------------------------------------------------ shipped plugins
# One library per kind of shipped plugin. The classes build ROS-free (a static library, also
# tested under sanitizers); the pluginlib library adds only the export macros, generated from
# plugin_description.xml, the one list of shipped plugins.
set(ABT_PLUGIN_DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/plugin_description.xml)
set(ABT_GENERATOR ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_plugin_sources.py)
set(ABT_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(ABT_SHIPPED_LIBRARIES)
function(abt_plugin_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES;LINK" ${ARGN})
  add_library(adaptive_bt_${name}_classes STATIC ${ARG_SOURCES})
  target_include_directories(adaptive_bt_${name}_classes PUBLIC $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>)
  target_link_libraries(adaptive_bt_${name}_classes PUBLIC adaptive_bt_api ${ARG_LINK})
  if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
    set(exports ${ABT_GENERATED_DIR}/${name}_exports.cpp)
    add_custom_command(OUTPUT ${exports}
      COMMAND ${ABT_PYTHON3} ${ABT_GENERATOR} ${ABT_PLUGIN_DESCRIPTION} exports adaptive_bt_${name} ${exports}
      DEPENDS ${ABT_PLUGIN_DESCRIPTION} ${ABT_GENERATOR}
      COMMENT "pluginlib exports of libadaptive_bt_${name} from plugin_description.xml")
    add_library(adaptive_bt_${name} SHARED ${exports})
    target_include_directories(adaptive_bt_${name} SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(adaptive_bt_${name} PRIVATE adaptive_bt_${name}_classes ${catkin_LIBRARIES})
    # Everything a plugin library uses must be linked into it or into what it links: a symbol
    # left for the loading process to provide would fail at dlopen, far from its cause.
    target_link_options(adaptive_bt_${name} PRIVATE -Wl,--no-undefined)
  endif()
  set(ABT_SHIPPED_LIBRARIES ${ABT_SHIPPED_LIBRARIES} adaptive_bt_${name} PARENT_SCOPE)
endfunction()

abt_plugin_library(selectors INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plugins/selectors/include
  SOURCES plugins/selectors/src/cost_minimizing_selector.cpp plugins/selectors/src/fixed_order_selector.cpp)
abt_plugin_library(estimators INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plugins/estimators/include
  SOURCES plugins/estimators/src/button_state_estimator.cpp plugins/estimators/src/object_weight_estimator.cpp
          plugins/estimators/src/valve_rotation_estimator.cpp)
abt_plugin_library(conditions INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/conditions/include
  SOURCES conditions/src/effort_limit_condition.cpp conditions/src/effort_signature_condition.cpp
    conditions/src/sensor_health_condition.cpp conditions/src/button_state_condition.cpp
    conditions/src/valve_seated_condition.cpp conditions/src/task_goal_reached_condition.cpp
    conditions/src/gripper_firm_condition.cpp conditions/src/gripper_spike_condition.cpp
    conditions/src/object_slip_condition.cpp)
abt_plugin_library(strategies INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/strategies/include
  SOURCES strategies/src/joint_twist_strategy.cpp strategies/src/head_on_grasp_node.cpp strategies/src/subtree_strategy.cpp
          strategies/src/side_grasp_twist_strategy.cpp strategies/src/grasp_owner.cpp
          strategies/src/button_press_strategy.cpp strategies/src/press_node.cpp
    strategies/src/item_grasp_strategy.cpp strategies/src/item_grasp_node.cpp strategies/src/item_place_strategy.cpp
    strategies/src/item_place_node.cpp strategies/src/lift_and_weigh_node.cpp)
abt_plugin_library(test_leaves INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plugins/test_leaves/include
  SOURCES plugins/test_leaves/src/test_leaves_library.cpp)
abt_plugin_library(robot_actions INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plugins/robot_actions/include
  SOURCES plugins/robot_actions/src/robot_actions_library.cpp plugins/robot_actions/src/move_arm_to_joints_node.cpp
          plugins/robot_actions/src/gripper_node.cpp plugins/robot_actions/src/walk_base_node.cpp
          plugins/robot_actions/src/stop_arm_node.cpp plugins/robot_actions/src/is_grasping_node.cpp)

# The same classes in-process, for tools and tests that run without pluginlib.
set(ABT_REGISTRY_SOURCE ${ABT_GENERATED_DIR}/shipped_plugins.cpp)
add_custom_command(OUTPUT ${ABT_REGISTRY_SOURCE}
  COMMAND ${ABT_PYTHON3} ${ABT_GENERATOR} ${ABT_PLUGIN_DESCRIPTION} registry ${ABT_REGISTRY_SOURCE} ${ABT_SHIPPED_LIBRARIES}
  DEPENDS ${ABT_PLUGIN_DESCRIPTION} ${ABT_GENERATOR}
  COMMENT "in-process registry of the shipped plugins from plugin_description.xml")
# What plugin_description.xml declares beyond the classes (their parameters), without them.
set(ABT_PARAMETERS_SOURCE ${ABT_GENERATED_DIR}/shipped_plugin_parameters.cpp)
add_custom_command(OUTPUT ${ABT_PARAMETERS_SOURCE}
  COMMAND ${ABT_PYTHON3} ${ABT_GENERATOR} ${ABT_PLUGIN_DESCRIPTION} parameters ${ABT_PARAMETERS_SOURCE}
  DEPENDS ${ABT_PLUGIN_DESCRIPTION} ${ABT_GENERATOR}
  COMMENT "declared parameters of the shipped plugins from plugin_description.xml")
add_library(adaptive_bt_shipped_parameters STATIC ${ABT_PARAMETERS_SOURCE})
target_include_directories(adaptive_bt_shipped_parameters PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugins/shipped/include>)
target_link_libraries(adaptive_bt_shipped_parameters PUBLIC adaptive_bt_api)
add_library(adaptive_bt_shipped_registry STATIC ${ABT_REGISTRY_SOURCE})
target_include_directories(adaptive_bt_shipped_registry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugins/shipped/include>)
target_link_libraries(adaptive_bt_shipped_registry PUBLIC adaptive_bt_shipped_parameters)
foreach(lib ${ABT_SHIPPED_LIBRARIES})
  target_link_libraries(adaptive_bt_shipped_registry PUBLIC ${lib}_classes)
endforeach()

#------------------------------------------------------------------------------------ planning
# Motion planning (ROS-free, docs/planning.md). OMPL and FCL stay private, each in one .cpp:
# a file that includes them costs seconds and hundreds of MB to compile.
find_package(ompl REQUIRED)  # OMPL 1.5.2: variables only, no imported target
find_package(fcl REQUIRED)   # imported target `fcl`
add_library(adaptive_bt_planning
  planning/src/cartesian_planner.cpp
  planning/src/collision_checker.cpp
  planning/src/collision_shape.cpp
  planning/src/joint_space_planner.cpp
  planning/src/path_timing.cpp
  planning/src/planning_engine.cpp
  planning/src/request_validation.cpp
  planning/src/robot_geometry.cpp
  planning/src/scene_geometry.cpp)
target_include_directories(adaptive_bt_planning PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/planning/include>)
target_link_libraries(adaptive_bt_planning PUBLIC adaptive_bt_api adaptive_bt_sim PRIVATE ${OMPL_LIBRARIES} fcl)
# OMPL's headers only where they are used (its OMPL_INCLUDE_DIRS also lists /usr/include).
set_source_files_properties(planning/src/joint_space_planner.cpp PROPERTIES COMPILE_OPTIONS "-isystem;${OMPL_INCLUDE_DIR}")

#------------------------------------------------------------------------------ lockstep host
# The simulator behind the robot interfaces, in one process (ROS-free): above sim/ and the
# runtime, below the tools.
add_library(adaptive_bt_lockstep
  sim/lockstep/src/lockstep_host.cpp
  sim/lockstep/src/motion_state.cpp
  sim/lockstep/src/sim_arm_motion.cpp
  sim/lockstep/src/sim_base_motion.cpp
  sim/lockstep/src/sim_clock.cpp
  sim/lockstep/src/sim_device_perception.cpp
  sim/lockstep/src/sim_device_state_source.cpp
  sim/lockstep/src/sim_gripper.cpp
  sim/lockstep/src/sim_joint_state_source.cpp
  sim/lockstep/src/sim_motion_planner.cpp
  sim/lockstep/src/reporting_device_perception.cpp
  sim/lockstep/src/reporting_motion_planner.cpp)
target_include_directories(adaptive_bt_lockstep PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/lockstep/include>)
target_link_libraries(adaptive_bt_lockstep PUBLIC adaptive_bt_runtime adaptive_bt_sim adaptive_bt_sim_camera adaptive_bt_perception adaptive_bt_planning)

#------------------------------------------------------------------------------- ROS layers
if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
  include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

  # pluginlib behind the PluginCatalog (ROS).
  add_library(adaptive_bt_plugin_loader plugins/loader/src/plugin_loader.cpp)
  target_include_directories(adaptive_bt_plugin_loader PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugins/loader/include>)
  target_link_libraries(adaptive_bt_plugin_loader PUBLIC adaptive_bt_api ${catkin_LIBRARIES})

  # The robot interfaces under ROS (RosDevicePerception, RosMotionPlanner: actionlib clients of
  # the nodelets below) and the message conversions both sides share.
  add_library(adaptive_bt_ros_clients
    nodelets/clients/src/ros_conversions.cpp
    nodelets/clients/src/ros_device_perception.cpp
    nodelets/clients/src/ros_motion_planner.cpp)
  target_include_directories(adaptive_bt_ros_clients PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/nodelets/clients/include> ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(adaptive_bt_ros_clients PUBLIC adaptive_bt_api adaptive_bt_planning ${catkin_LIBRARIES})
  add_dependencies(adaptive_bt_ros_clients ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

  # The hardware (and the simulator as its Hardware backend), perception and planning nodelets,
  # loaded into a manager.
  add_library(adaptive_bt_nodelets
    nodelets/hardware/hardware_nodelet.cpp
    nodelets/hardware/hardware_parameters.cpp
    nodelets/hardware/sim_camera_exposure.cpp
    nodelets/hardware/sim_hardware.cpp
    nodelets/perception/perception_nodelet.cpp
    nodelets/planning/planning_nodelet.cpp)
  target_include_directories(adaptive_bt_nodelets PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(adaptive_bt_nodelets adaptive_bt_lockstep adaptive_bt_ros_clients ${catkin_LIBRARIES})
  add_dependencies(adaptive_bt_nodelets ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

  # The ROS executor (docs/executor.md): the robot interfaces over ROS, the resource providers,
  # the RunTask server and the topics around the ROS-free TaskExecutor; loaded as
  # adaptive_bt/ExecutorNodelet or run as the standalone `executor` node.
  add_library(adaptive_bt_executor_ros
    nodelets/executor/executor_host.cpp
    nodelets/executor/executor_parameters.cpp
    nodelets/executor/report_worker.cpp
    nodelets/executor/runtime_event_publisher.cpp
    nodelets/executor/resources/ros_arm_motion.cpp
    nodelets/executor/resources/ros_base_motion.cpp
    nodelets/executor/resources/ros_clock.cpp
    nodelets/executor/resources/ros_gripper_control.cpp
    nodelets/executor/resources/ros_joint_state_source.cpp
    nodelets/executor/resources/tf_device_state_source.cpp
    nodelets/executor/resources/wrist_device_state_source.cpp)
  target_include_directories(adaptive_bt_executor_ros
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor/include>
    PRIVATE ${CATKIN_DEVEL_PREFIX}/include ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
  target_link_libraries(adaptive_bt_executor_ros PUBLIC adaptive_bt_executor adaptive_bt_plugin_loader adaptive_bt_sim
    adaptive_bt_ros_clients adaptive_bt_report ${catkin_LIBRARIES} PRIVATE adaptive_bt_experience)
  add_dependencies(adaptive_bt_executor_ros ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})
  add_library(adaptive_bt_executor_nodelets nodelets/executor/executor_nodelet.cpp
    nodelets/executor/tf_device_state_provider.cpp
    nodelets/executor/wrist_device_state_provider.cpp)
  target_include_directories(adaptive_bt_executor_nodelets PRIVATE ${CATKIN_DEVEL_PREFIX}/include
    ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
  target_link_libraries(adaptive_bt_executor_nodelets adaptive_bt_executor_ros)
  add_executable(executor nodelets/executor/executor_node.cpp)
  target_include_directories(executor PRIVATE ${CATKIN_DEVEL_PREFIX}/include ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
  target_link_libraries(executor adaptive_bt_executor_ros)
  add_executable(bt_monitor tools/bt_monitor.cpp)
  target_include_directories(bt_monitor PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(bt_monitor adaptive_bt_monitor_view ${catkin_LIBRARIES})
  add_dependencies(bt_monitor ${PROJECT_NAME}_generate_messages_cpp)
  add_executable(run_task tools/run_task.cpp)
  target_include_directories(run_task PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(run_task ${catkin_LIBRARIES})
  add_dependencies(run_task ${PROJECT_NAME}_generate_messages_cpp)

  # Tools load every plugin, ours included, through pluginlib, as an integrator's would be.
  add_executable(bt_run tools/bt_run.cpp)
  target_compile_definitions(bt_run PRIVATE ADAPTIVE_BT_WITH_PLUGINS)
  target_link_libraries(bt_run adaptive_bt_runtime adaptive_bt_plugin_loader adaptive_bt_shipped_parameters)
  add_executable(sim_demo tools/sim_demo.cpp)
  target_compile_definitions(sim_demo PRIVATE ADAPTIVE_BT_WITH_PLUGINS)
  target_link_libraries(sim_demo adaptive_bt_lockstep adaptive_bt_plugin_loader)
else()
  add_executable(bt_run tools/bt_run.cpp)
  target_link_libraries(bt_run adaptive_bt_runtime adaptive_bt_shipped_registry)
  add_executable(sim_demo tools/sim_demo.cpp)
  target_link_libraries(sim_demo adaptive_bt_lockstep adaptive_bt_shipped_registry)
endif()
target_compile_definitions(sim_demo PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(experience tools/experience.cpp)
target_link_libraries(experience adaptive_bt_experience SQLite::SQLite3)

# The report of a run (docs/executor.md, "The report"): ROS-free, for build/bin/report and the
# executor. It reads the store through the store's own statement class.
add_library(adaptive_bt_report tools/report/src/trial_record.cpp tools/report/src/report_documents.cpp
  tools/report/src/run_report_writer.cpp)
target_include_directories(adaptive_bt_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/tools/report/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/src/experience ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(adaptive_bt_report PUBLIC adaptive_bt_core PRIVATE adaptive_bt_experience SQLite::SQLite3)
target_compile_definitions(adaptive_bt_report PRIVATE
  ABT_PLOT_TIMELINE_TOOL="${CMAKE_CURRENT_SOURCE_DIR}/tools/plot_timeline.py")
add_executable(report tools/report.cpp)
target_link_libraries(report adaptive_bt_report)
# bt_monitor's screen, ROS-free (tested without a master); bt_monitor itself is a roscpp node.
add_library(adaptive_bt_monitor_view tools/monitor/monitor_view.cpp)
target_include_directories(adaptive_bt_monitor_view PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/tools>)

add_executable(perception_eval tools/perception_eval.cpp)
target_link_libraries(perception_eval adaptive_bt_sim_camera adaptive_bt_perception)
target_compile_definitions(perception_eval PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# build/bin/<tool>: runnable without sourcing anything. The wrapper puts this package's
# source folder on ROS_PACKAGE_PATH (plugin XML) and its devel space on CMAKE_PREFIX_PATH
# (plugin libraries), ahead of whatever the caller already has.
set(ABT_TOOLS bt_run experience sim_demo perception_eval report)
if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
  list(APPEND ABT_TOOLS executor run_task bt_monitor)
endif()
foreach(tool ${ABT_TOOLS})
  set(ABT_TOOL_NAME ${tool})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/tools/tool_wrapper.sh.in ${CMAKE_BINARY_DIR}/bin/${tool} @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()

#------------------------------------------------------------------------------------- tests
if(ADAPTIVE_BT_ROS_FREE_ONLY OR CATKIN_ENABLE_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  set(ABT_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/test/data)
  set(ABT_BENCH_TREES_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/design/bench_trees)

  # A unit test without a ROS master: a plain gtest under ctest, in both build kinds.
  function(abt_add_unit_test name)
    if(ADAPTIVE_BT_ROS_FREE_ONLY)
      add_executable(${name} ${ARGN})
      add_test(NAME ${name} COMMAND ${name})
    else()
      catkin_add_gtest(${name} ${ARGN})
    endif()
    target_link_libraries(${name} adaptive_bt_core GTest::gtest GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE
      ABT_TEST_DATA_DIR="${ABT_TEST_DATA_DIR}"
      ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endfunction()

  abt_add_unit_test(any_test test/unit/any_test.cpp)
  abt_add_unit_test(blackboard_test test/unit/blackboard_test.cpp)
  abt_add_unit_test(script_test test/unit/script_test.cpp)
  abt_add_unit_test(control_nodes_test test/unit/control_nodes_test.cpp)
  abt_add_unit_test(decorator_nodes_test test/unit/decorator_nodes_test.cpp)
  abt_add_unit_test(action_nodes_test test/unit/action_nodes_test.cpp)
  abt_add_unit_test(semantics_examples_test test/unit/semantics_examples_test.cpp)
  abt_add_unit_test(loader_test test/unit/loader_test.cpp)
  # tinyxml2 (BT.CPP's parser) is the reference the engine's own XML reader is checked against.
  abt_add_unit_test(xml_reader_test test/unit/xml_reader_test.cpp)
  target_link_libraries(xml_reader_test tinyxml2::tinyxml2)
  target_compile_definitions(xml_reader_test PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ABT_BENCH_TREES_DIR="${ABT_BENCH_TREES_DIR}")
  abt_add_unit_test(ports_test test/unit/ports_test.cpp)
  abt_add_unit_test(random_tree_test test/unit/random_tree_test.cpp)
  abt_add_unit_test(fuzz_corpus_test test/unit/fuzz_corpus_test.cpp)
  target_compile_definitions(fuzz_corpus_test PRIVATE ABT_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/fuzz")
  target_link_libraries(fuzz_corpus_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(tree_state_observer_test test/unit/tree_state_observer_test.cpp)

  # The simulator (ROS-free).
  abt_add_unit_test(sim_test test/unit/sim_test.cpp)
  target_link_libraries(sim_test adaptive_bt_sim)

  # Motion planning (ROS-free): the collision model, OMPL, Cartesian paths, the lockstep planner.
  abt_add_unit_test(planning_test test/unit/planning_test.cpp)
  target_link_libraries(planning_test adaptive_bt_planning)
  abt_add_unit_test(sim_motion_planner_test test/unit/sim_motion_planner_test.cpp)
  target_link_libraries(sim_motion_planner_test adaptive_bt_lockstep)

  # The hardware nodelet's goal hand-over (header-only, ROS-free).
  abt_add_unit_test(goal_slot_test test/unit/goal_slot_test.cpp)
  target_include_directories(goal_slot_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/hardware)

  # The adaptive layer (ROS-free).
  abt_add_unit_test(experience_store_test test/unit/experience_store_test.cpp)
  target_link_libraries(experience_store_test adaptive_bt_experience SQLite::SQLite3)
  abt_add_unit_test(monitor_view_test test/unit/monitor_view_test.cpp)
  target_link_libraries(monitor_view_test adaptive_bt_monitor_view)
  abt_add_unit_test(run_report_test test/unit/run_report_test.cpp)
  target_link_libraries(run_report_test adaptive_bt_report adaptive_bt_experience)
  abt_add_unit_test(selector_test test/unit/selector_test.cpp)
  target_link_libraries(selector_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(conditions_test test/unit/conditions_test.cpp)
  target_link_libraries(conditions_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(button_state_condition_test test/unit/button_state_condition_test.cpp)
  target_link_libraries(button_state_condition_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(adaptive_task_test test/unit/adaptive_task_test.cpp)
  target_link_libraries(adaptive_task_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(plugin_errors_test test/unit/plugin_errors_test.cpp)
  target_link_libraries(plugin_errors_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(stop_with_recovery_test test/unit/stop_with_recovery_test.cpp)
  target_link_libraries(stop_with_recovery_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(task_executor_test test/unit/task_executor_test.cpp)
  target_link_libraries(task_executor_test adaptive_bt_executor adaptive_bt_shipped_registry)
  # The generic robot actions in lockstep, and a task whose setup they make under the executor.
  abt_add_unit_test(robot_actions_test test/unit/robot_actions_test.cpp)
  target_link_libraries(robot_actions_test adaptive_bt_lockstep adaptive_bt_executor adaptive_bt_shipped_registry)
  # The runtime's pipeline, stage by stage.
  abt_add_unit_test(adaptive_task_spec_test test/unit/adaptive_task_spec_test.cpp)
  target_link_libraries(adaptive_task_spec_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(attempt_ledger_test test/unit/attempt_ledger_test.cpp)
  target_link_libraries(attempt_ledger_test adaptive_bt_runtime)
  # The lockstep host: simulator, resources and runtime together.
  abt_add_unit_test(lockstep_valve_test test/unit/lockstep_valve_test.cpp)
  target_link_libraries(lockstep_valve_test adaptive_bt_lockstep adaptive_bt_shipped_registry)
  abt_add_unit_test(side_grasp_twist_test test/unit/side_grasp_twist_test.cpp)
  target_link_libraries(side_grasp_twist_test adaptive_bt_lockstep adaptive_bt_shipped_registry)
  # The paper's tasks as sim_demo --task runs them (docs/tasks.md).
  abt_add_unit_test(paper_tasks_test test/unit/paper_tasks_test.cpp)
  target_link_libraries(paper_tasks_test adaptive_bt_lockstep adaptive_bt_shipped_registry)
  abt_add_unit_test(lockstep_estop_test test/unit/lockstep_estop_test.cpp)
  target_link_libraries(lockstep_estop_test adaptive_bt_lockstep adaptive_bt_shipped_registry)
  abt_add_unit_test(groceries_conditions_test test/unit/groceries_conditions_test.cpp)
  target_link_libraries(groceries_conditions_test adaptive_bt_runtime adaptive_bt_shipped_registry)
  abt_add_unit_test(lockstep_groceries_test test/unit/lockstep_groceries_test.cpp)
  target_link_libraries(lockstep_groceries_test adaptive_bt_lockstep adaptive_bt_shipped_registry)
  abt_add_unit_test(lockstep_host_test test/unit/lockstep_host_test.cpp)
  target_link_libraries(lockstep_host_test adaptive_bt_lockstep adaptive_bt_shipped_registry)
  # The Groot2 models: of <AdaptiveTask> against its parser and the shipped plugins, of documents.
  abt_add_unit_test(groot_models_test test/unit/groot_models_test.cpp)
  target_link_libraries(groot_models_test adaptive_bt_lockstep adaptive_bt_shipped_registry)

  # Perception on images of the synthetic wrist camera, and behind DevicePerception in lockstep.
  abt_add_unit_test(camera_scene_test test/unit/camera_scene_test.cpp)
  target_link_libraries(camera_scene_test adaptive_bt_sim_camera)
  abt_add_unit_test(perception_test test/unit/perception_test.cpp)
  target_link_libraries(perception_test adaptive_bt_sim_camera adaptive_bt_perception)
  abt_add_unit_test(handle_angle_test test/unit/handle_angle_test.cpp)
  target_link_libraries(handle_angle_test adaptive_bt_sim_camera adaptive_bt_perception)
  abt_add_unit_test(lockstep_perception_test test/unit/lockstep_perception_test.cpp)
  target_link_libraries(lockstep_perception_test adaptive_bt_lockstep adaptive_bt_shipped_registry)

  # bt_run against its command-line contract (runs the built tool through its wrapper).
  add_test(NAME bt_run_cli_test
    COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/bt_run_cli_test.sh ${CMAKE_BINARY_DIR}/bin/bt_run
            ${CMAKE_CURRENT_SOURCE_DIR}/test/cli)

  # Every shipped tree carries the Groot2 model of what it uses, as bt_run --models has it.
  add_test(NAME tree_models_test
    COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/tree_models_test.sh ${CMAKE_BINARY_DIR}/bin/bt_run
            ${CMAKE_CURRENT_SOURCE_DIR} ${ABT_PYTHON3})

  # The include rules of docs/architecture.md.
  add_test(NAME layering_test COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/layering_test.sh
                                      ${CMAKE_CURRENT_SOURCE_DIR})

  # perception_eval's accuracy targets on a shortened run (docs/perception.md).
  add_test(NAME perception_eval_test
    COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/perception_eval_test.sh ${CMAKE_BINARY_DIR}/bin/perception_eval)

  add_test(NAME adaptive_cli_test
    COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/adaptive_cli_test.sh ${CMAKE_BINARY_DIR}/bin
            ${CMAKE_CURRENT_SOURCE_DIR})

  if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
    # An integrator's package, built on its own against our devel space (the core is not
    # rebuilt), then loaded by name through pluginlib.
    set(ABT_TEST_PLUGINS_BUILD ${CMAKE_BINARY_DIR}/test_plugins_build)
    add_test(NAME build_test_plugin_package
      COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/test_plugins/build_package.sh
              ${CMAKE_CURRENT_SOURCE_DIR}/test/test_plugins ${ABT_TEST_PLUGINS_BUILD} ${CATKIN_DEVEL_PREFIX})
    set_tests_properties(build_test_plugin_package PROPERTIES FIXTURES_SETUP test_plugins TIMEOUT 600)
    # The same package against an install of adaptive_bt: the installed headers suffice, and it
    # links the API's libraries only.
    add_test(NAME build_test_plugin_package_installed
      COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/test_plugins/build_against_install.sh
              ${CMAKE_CURRENT_SOURCE_DIR}/test/test_plugins ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test_plugins_installed)
    set_tests_properties(build_test_plugin_package_installed PROPERTIES TIMEOUT 600)

    catkin_add_gtest(plugin_loading_test test/unit/plugin_loading_test.cpp)
    target_link_libraries(plugin_loading_test adaptive_bt_runtime adaptive_bt_plugin_loader tinyxml2::tinyxml2
      GTest::gtest GTest::gtest_main)
    target_compile_definitions(plugin_loading_test PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    add_dependencies(plugin_loading_test ${ABT_SHIPPED_LIBRARIES})
    # catkin's test wrapper resets ROS_PACKAGE_PATH and CMAKE_PREFIX_PATH from the devel space,
    # so the test package is passed in ABT_TEST_* variables that the tests prepend themselves.
    set(ABT_PLUGIN_ENV
      "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR}/test/test_plugins:${CMAKE_CURRENT_SOURCE_DIR}"
      "CMAKE_PREFIX_PATH=${ABT_TEST_PLUGINS_BUILD}/devel:${CATKIN_DEVEL_PREFIX}"
      "ABT_TEST_ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR}/test/test_plugins"
      "ABT_TEST_CMAKE_PREFIX_PATH=${ABT_TEST_PLUGINS_BUILD}/devel"
      "ROS_HOME=${CMAKE_BINARY_DIR}/ros_home")
    set_tests_properties(_ctest_adaptive_bt_gtest_plugin_loading_test PROPERTIES
      FIXTURES_REQUIRED test_plugins ENVIRONMENT "${ABT_PLUGIN_ENV}")

    add_test(NAME bt_run_plugins_test
      COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/bt_run_plugins_test.sh ${CMAKE_BINARY_DIR}/bin/bt_run
              ${CMAKE_CURRENT_SOURCE_DIR}/test/cli)
    set_tests_properties(bt_run_plugins_test PROPERTIES
      FIXTURES_REQUIRED test_plugins ENVIRONMENT "${ABT_PLUGIN_ENV}")

    # The perception and planning nodelets' messages, without a master.
    abt_add_unit_test(ros_conversions_test test/unit/ros_conversions_test.cpp)
    target_link_libraries(ros_conversions_test adaptive_bt_ros_clients)
    # The valve's rotation under ROS from the grasped wrist, fed joint-state messages.
    abt_add_unit_test(wrist_device_state_source_test test/unit/wrist_device_state_source_test.cpp)
    target_include_directories(wrist_device_state_source_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
    target_link_libraries(wrist_device_state_source_test adaptive_bt_executor_ros adaptive_bt_lockstep)
    # The executor's report worker: the plot child's descriptors and process group.
    abt_add_unit_test(report_worker_test test/unit/report_worker_test.cpp)
    target_include_directories(report_worker_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
    target_link_libraries(report_worker_test adaptive_bt_executor_ros)
    # The executor's check of its private parameter names, without a master.
    abt_add_unit_test(executor_parameters_test test/unit/executor_parameters_test.cpp)
    target_include_directories(executor_parameters_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
    target_link_libraries(executor_parameters_test adaptive_bt_executor_ros)
    abt_add_unit_test(camera_messages_test test/unit/camera_messages_test.cpp)
    target_include_directories(camera_messages_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/perception)
    target_link_libraries(camera_messages_test adaptive_bt_perception ${catkin_LIBRARIES})

    # The hardware nodelet in a manager: joint states, /clock, tf, the arm action.
    add_rostest_gtest(hardware_rostest test/integration/hardware_nodelet.test test/integration/hardware_rostest.cpp)
    target_include_directories(hardware_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
    target_link_libraries(hardware_rostest ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(hardware_rostest adaptive_bt_nodelets ${PROJECT_NAME}_generate_messages_cpp)
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_hardware_nodelet.test PROPERTIES
      ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)

    # The hardware nodelet's private parameters: a wrong or unknown one fails the start, named.
    add_rostest_gtest(hardware_parameters_rostest test/integration/hardware_parameters.test
      test/integration/hardware_parameters_rostest.cpp)
    target_link_libraries(hardware_parameters_rostest ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(hardware_parameters_rostest adaptive_bt_nodelets)
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_hardware_parameters.test PROPERTIES
      ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)

    # The hardware nodelet on ScriptedHardware (test/test_plugins): backend faults, and goals
    # that finish before their goal callback has accepted them.
    foreach(hw_case faults acceptance)
      add_rostest_gtest(hardware_${hw_case}_rostest test/integration/hardware_${hw_case}.test
        test/integration/hardware_${hw_case}_rostest.cpp)
      target_include_directories(hardware_${hw_case}_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
      target_link_libraries(hardware_${hw_case}_rostest ${catkin_LIBRARIES} GTest::gtest)
      add_dependencies(hardware_${hw_case}_rostest adaptive_bt_nodelets ${PROJECT_NAME}_generate_messages_cpp)
      set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_hardware_${hw_case}.test PROPERTIES
        FIXTURES_REQUIRED test_plugins ENVIRONMENT "${ABT_PLUGIN_ENV}" TIMEOUT 300)
    endforeach()

    # The hardware, perception and planning nodelets in one manager, driven through the ROS
    # robot interfaces (test/rostest/): perception and the pre-grasp pose, the scene's faults,
    # planning's preemption.
    foreach(ros_case perception_planning perception_planning_faults planning_cancel)
      add_rostest_gtest(${ros_case}_rostest test/rostest/${ros_case}.test test/rostest/${ros_case}_rostest.cpp)
      target_include_directories(${ros_case}_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include
        ${CMAKE_CURRENT_SOURCE_DIR}/test/integration)
      target_link_libraries(${ros_case}_rostest adaptive_bt_ros_clients adaptive_bt_sim_camera ${catkin_LIBRARIES}
        GTest::gtest)
      add_dependencies(${ros_case}_rostest adaptive_bt_nodelets ${PROJECT_NAME}_generate_messages_cpp)
      set_tests_properties(_ctest_adaptive_bt_rostest_test_rostest_${ros_case}.test PROPERTIES
        ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)
    endforeach()
    # The executor (docs/executor.md) under a master, in one manager with the simulated
    # hardware: the real run, cancel with recovery, the standalone executor killed (heartbeat).
    foreach(ex_case run_task cancel heartbeat plugins fault)
      add_rostest_gtest(executor_${ex_case}_rostest test/integration/executor_${ex_case}.test
        test/integration/executor_${ex_case}_rostest.cpp)
      target_include_directories(executor_${ex_case}_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
      target_compile_definitions(executor_${ex_case}_rostest PRIVATE ABT_BT_MONITOR="${CMAKE_BINARY_DIR}/bin/bt_monitor")
      target_link_libraries(executor_${ex_case}_rostest adaptive_bt_sim adaptive_bt_experience ${catkin_LIBRARIES}
        GTest::gtest)
      add_dependencies(executor_${ex_case}_rostest adaptive_bt_nodelets adaptive_bt_executor_nodelets executor
        bt_monitor ${ABT_SHIPPED_LIBRARIES} ${PROJECT_NAME}_generate_messages_cpp)
      set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_executor_${ex_case}.test PROPERTIES
        ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)
    endforeach()
    # The standalone executor stopped with SIGINT halts its motion itself (the heartbeat test's
    # program, with signal INT).
    add_rostest(test/integration/executor_sigint.test DEPENDENCIES executor_heartbeat_rostest)
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_executor_sigint.test PROPERTIES
      ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)
    # launch/bringup.launch refuses sim:=false without hardware:=, and hardware:= with sim:=true.
    add_test(NAME bringup_launch_refusals_test COMMAND /bin/bash
      ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/bringup_launch_refusals_test.sh ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(bringup_launch_refusals_test PROPERTIES TIMEOUT 120
      ENVIRONMENT "ROS_HOME=${CMAKE_BINARY_DIR}/ros_home")
    # `make run` in CI, shortened (tools/run_demo.sh at three times real time, a fresh
    # experience store): fails on FAILURE, a missing summary line or a process left behind.
    add_test(NAME run_demo_ci_test COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/run_demo_ci_test.sh
      ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR} --rtf 3 --port 11511 --fresh-experience
      --experience ${CMAKE_BINARY_DIR}/ros_home/run_demo_ci.db --task-timeout 240)
    # The two real runs (simulation, perception, planning, the executor at 2-3x real time) run
    # alone: in a clean-clone CI run beside other load (a benchmark, the other tests) on 2 cores
    # their joint states went stale (the wrist tree's stale_after_s is 0.25 s of ROS time, 83 ms
    # of wall time at 3x) and every attempt failed.
    set_tests_properties(run_demo_ci_test PROPERTIES TIMEOUT 420 RUN_SERIAL TRUE
      ENVIRONMENT "ROS_HOME=${CMAKE_BINARY_DIR}/ros_home")
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_executor_run_task.test PROPERTIES RUN_SERIAL TRUE)
    # The stop path: the direct stop beside the cancel, and the cancel alone (~direct_stop false).
    add_rostest_gtest(executor_stop_rostest test/integration/executor_stop.test test/integration/executor_stop_rostest.cpp)
    target_include_directories(executor_stop_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
    target_link_libraries(executor_stop_rostest ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(executor_stop_rostest adaptive_bt_nodelets adaptive_bt_executor_nodelets
      ${ABT_SHIPPED_LIBRARIES} ${PROJECT_NAME}_generate_messages_cpp)
    add_rostest(test/integration/executor_stop_cancel_only.test DEPENDENCIES executor_stop_rostest)
    foreach(stop_case stop stop_cancel_only)
      set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_executor_${stop_case}.test PROPERTIES
        ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)
    endforeach()
    # The robot interfaces over ROS against action servers that fail on purpose: no hardware.
    add_rostest_gtest(executor_resources_rostest test/integration/executor_resources.test
      test/integration/executor_resources_rostest.cpp)
    target_include_directories(executor_resources_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include
      ${CMAKE_CURRENT_SOURCE_DIR}/nodelets/executor)
    target_link_libraries(executor_resources_rostest adaptive_bt_executor_ros adaptive_bt_shipped_registry
      adaptive_bt_experience ${catkin_LIBRARIES} GTest::gtest GTest::gmock)
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_executor_resources.test PROPERTIES
      ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 120)
    # The integrator's plugins, the bad starts and ScriptedHardware need the test plugin package.
    foreach(ex_case plugins fault)
      set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_executor_${ex_case}.test PROPERTIES
        FIXTURES_REQUIRED test_plugins ENVIRONMENT "${ABT_PLUGIN_ENV}")
    endforeach()

    # A rostest: the node library loaded by a ROS node under a master.
    add_rostest_gtest(plugin_rostest test/integration/plugin_loading.test test/integration/plugin_rostest.cpp)
    target_link_libraries(plugin_rostest adaptive_bt_runtime adaptive_bt_plugin_loader GTest::gtest)
    add_dependencies(plugin_rostest ${ABT_SHIPPED_LIBRARIES})
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_plugin_loading.test PROPERTIES
      FIXTURES_REQUIRED test_plugins ENVIRONMENT "${ABT_PLUGIN_ENV}")
  endif()
endif()

#-------------------------------------------------------------------------------- benchmarks
if(ADAPTIVE_BT_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_engine bench/bench_engine.cpp)
    target_link_libraries(bench_engine adaptive_bt_core benchmark::benchmark)
    set_target_properties(bench_engine PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    target_compile_definitions(bench_engine PRIVATE
      ABT_BENCH_TREES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/design/bench_trees")
    add_executable(bench_sim bench/bench_sim.cpp)
    target_link_libraries(bench_sim adaptive_bt_sim benchmark::benchmark)
    target_compile_definitions(bench_sim PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    set_target_properties(bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    add_executable(bench_planning bench/bench_planning.cpp)
    target_link_libraries(bench_planning adaptive_bt_planning benchmark::benchmark)
    target_compile_definitions(bench_planning PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    set_target_properties(bench_planning PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    add_executable(bench_adaptive bench/bench_adaptive.cpp)
    target_link_libraries(bench_adaptive adaptive_bt_runtime adaptive_bt_shipped_registry benchmark::benchmark)
    set_target_properties(bench_adaptive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    add_executable(bench_perception bench/bench_perception.cpp)
    target_link_libraries(bench_perception adaptive_bt_sim_camera adaptive_bt_perception benchmark::benchmark)
    target_compile_definitions(bench_perception PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    set_target_properties(bench_perception PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endif()
  # The reaction latency of the stop path under ROS (docs/performance.md): its own harness, not
  # Google Benchmark. The ctest entry runs a short form and checks the run is complete and sane
  # (the program's exit status), never a time.
  if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
    add_executable(bench_reaction bench/bench_reaction.cpp)
    target_include_directories(bench_reaction PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
    target_link_libraries(bench_reaction ${catkin_LIBRARIES})
    add_dependencies(bench_reaction adaptive_bt_nodelets adaptive_bt_executor_nodelets executor
      ${ABT_SHIPPED_LIBRARIES} ${PROJECT_NAME}_generate_messages_cpp)
    target_compile_definitions(bench_reaction PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      ABT_EXECUTOR_PATH="$<TARGET_FILE:executor>")
    set_target_properties(bench_reaction PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    add_test(NAME bench_reaction_short
      COMMAND ${CMAKE_BINARY_DIR}/catkin_generated/env_cached.sh ${CMAKE_BINARY_DIR}/bin/bench_reaction --crossings 200)
    set_tests_properties(bench_reaction_short PROPERTIES TIMEOUT 180
      ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home")
  endif()
endif()

#--------------------------------------------------------------------------------------- fuzz
if(ADAPTIVE_BT_FUZZ)
  add_executable(fuzz_adaptive_task test/fuzz/fuzz_adaptive_task.cpp)
  target_link_libraries(fuzz_adaptive_task adaptive_bt_runtime adaptive_bt_shipped_registry)
  target_compile_options(fuzz_adaptive_task PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_adaptive_task PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_adaptive_task PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  foreach(target fuzz_xml_loader fuzz_script_parser)
    add_executable(${target} test/fuzz/${target}.cpp)
    target_link_libraries(${target} adaptive_bt_core)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()

#------------------------------------------------------------------------------------ install
if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
  # Plugin libraries go where plugin_description.xml's "lib/lib<name>" finds them.
  install(TARGETS adaptive_bt_core adaptive_bt_experience adaptive_bt_runtime adaptive_bt_plugin_loader adaptive_bt_sim
    adaptive_bt_perception adaptive_bt_sim_camera adaptive_bt_planning adaptive_bt_lockstep adaptive_bt_nodelets
    adaptive_bt_ros_clients ${ABT_SHIPPED_LIBRARIES}
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
  install(TARGETS adaptive_bt_executor adaptive_bt_executor_ros adaptive_bt_executor_nodelets
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(TARGETS bt_run experience sim_demo perception_eval executor run_task
    RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  # The plugin API and what it stands on; shipped plugins' headers stay private to their libraries.
  install(DIRECTORY core/include/ plugins/include/ plugins/loader/include/ nodelets/executor/include/
    DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
  install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()
