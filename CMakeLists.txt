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

if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
  find_package(catkin REQUIRED COMPONENTS roscpp pluginlib rostest nodelet actionlib actionlib_msgs
    sensor_msgs std_msgs rosgraph_msgs geometry_msgs tf2_ros tf2_eigen message_generation)
  add_message_files(FILES JointTrajectoryPoint.msg)
  add_action_files(FILES ExecuteJointTrajectory.action GripperCommand.action NavigateBase.action)
  generate_messages(DEPENDENCIES std_msgs actionlib_msgs)
  catkin_package(
    INCLUDE_DIRS core/include plugins/include conditions/include strategies/include sim/include
    LIBRARIES adaptive_bt_core adaptive_bt_experience adaptive_bt_adaptive adaptive_bt_sim adaptive_bt_plugins
    CATKIN_DEPENDS roscpp pluginlib nodelet actionlib actionlib_msgs sensor_msgs std_msgs message_runtime)
  set(ABT_BIN_DIR ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
else()
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/libexec)
  set(ABT_BIN_DIR ${CMAKE_BINARY_DIR}/libexec)
endif()

#--------------------------------------------------------------------------------------- core
add_library(adaptive_bt_core
  core/src/basic_types.cpp
  core/src/blackboard.cpp
  core/src/builtin_nodes.cpp
  core/src/clock.cpp
  core/src/factory.cpp
  core/src/script.cpp
  core/src/test_leaves.cpp
  core/src/tree.cpp
  core/src/tree_node.cpp
  core/src/xml_document.cpp)
target_include_directories(adaptive_bt_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>
  $<INSTALL_INTERFACE:include>)

# The experience store (SQLite stays private to it).
add_library(adaptive_bt_experience
  core/src/experience/attempt_record.cpp
  core/src/experience/sqlite_experience_store.cpp)
target_link_libraries(adaptive_bt_experience PUBLIC adaptive_bt_core PRIVATE SQLite::SQLite3)

#-------------------------------------------------------------------------------------- sim
# ROS-free simulator: the Z1 arm, the compliant base, devices, objects, faults.
add_library(adaptive_bt_sim
  sim/src/arm_model.cpp
  sim/src/compliant_base.cpp
  sim/src/estop.cpp
  sim/src/grocery_item.cpp
  sim/src/scene.cpp
  sim/src/simulator.cpp
  sim/src/trajectory_executor.cpp
  sim/src/valve.cpp)
target_include_directories(adaptive_bt_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>)
target_link_libraries(adaptive_bt_sim PUBLIC Eigen3::Eigen PRIVATE ${YAML_CPP_LIBRARIES})

#------------------------------------------------------------------------- adaptive layer
# ROS-free: the plugin API (header-only), the adaptive runtime and the plugins we ship.
add_library(adaptive_bt_adaptive
  plugins/src/adaptive/adaptive_runtime.cpp
  plugins/src/adaptive/builtin_plugins.cpp
  plugins/src/selectors/cost_minimizing_selector.cpp
  plugins/src/selectors/fixed_order_selector.cpp
  plugins/src/estimators/button_state_estimator.cpp
  plugins/src/estimators/object_weight_estimator.cpp
  plugins/src/estimators/valve_rotation_estimator.cpp
  conditions/src/effort_limit_condition.cpp
  conditions/src/effort_signature_condition.cpp
  strategies/src/joint_twist_strategy.cpp)
target_include_directories(adaptive_bt_adaptive PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugins/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/conditions/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/strategies/include>)
target_link_libraries(adaptive_bt_adaptive PUBLIC adaptive_bt_experience)

#------------------------------------------------------------------------------- ROS layers
if(NOT ADAPTIVE_BT_ROS_FREE_ONLY)
  include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

  add_library(adaptive_bt_plugins plugins/src/plugin_loader.cpp plugins/src/plugin_exports.cpp
    plugins/src/test_leaves_library.cpp)
  target_include_directories(adaptive_bt_plugins PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/plugins/include)
  target_link_libraries(adaptive_bt_plugins PUBLIC adaptive_bt_adaptive ${catkin_LIBRARIES})

  # The hardware nodelet (and the simulator as its Hardware backend), loaded into a manager.
  add_library(adaptive_bt_nodelets nodelets/hardware/hardware_nodelet.cpp nodelets/hardware/sim_hardware.cpp)
  target_include_directories(adaptive_bt_nodelets PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(adaptive_bt_nodelets adaptive_bt_adaptive adaptive_bt_sim ${catkin_LIBRARIES})
  add_dependencies(adaptive_bt_nodelets ${PROJECT_NAME}_generate_messages_cpp ${catkin_EXPORTED_TARGETS})

  add_executable(bt_run tools/bt_run.cpp)
  target_compile_definitions(bt_run PRIVATE ADAPTIVE_BT_WITH_PLUGINS)
  target_link_libraries(bt_run adaptive_bt_plugins)
else()
  add_executable(bt_run tools/bt_run.cpp)
  target_link_libraries(bt_run adaptive_bt_adaptive)
endif()

add_executable(sim_demo tools/sim_demo.cpp)
target_link_libraries(sim_demo adaptive_bt_adaptive adaptive_bt_sim)
target_compile_definitions(sim_demo PRIVATE ABT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(experience tools/experience.cpp)
target_link_libraries(experience adaptive_bt_experience SQLite::SQLite3)

# build/bin/<tool>: runnable without sourcing anything. The wrapper puts this package's
# source folder on ROS_PACKAGE_PATH (plugin XML) and its devel space on CMAKE_PREFIX_PATH
# (plugin libraries), ahead of whatever the caller already has.
set(ABT_TOOLS bt_run experience sim_demo)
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
  target_link_libraries(fuzz_corpus_test adaptive_bt_adaptive)

  # The simulator (ROS-free).
  abt_add_unit_test(sim_test test/unit/sim_test.cpp)
  target_link_libraries(sim_test adaptive_bt_sim)

  # The adaptive layer (ROS-free).
  abt_add_unit_test(experience_store_test test/unit/experience_store_test.cpp)
  target_link_libraries(experience_store_test adaptive_bt_experience SQLite::SQLite3)
  abt_add_unit_test(selector_test test/unit/selector_test.cpp)
  target_link_libraries(selector_test adaptive_bt_adaptive)
  abt_add_unit_test(lockstep_valve_test test/unit/lockstep_valve_test.cpp)
  target_link_libraries(lockstep_valve_test adaptive_bt_adaptive adaptive_bt_sim)
  abt_add_unit_test(adaptive_task_test test/unit/adaptive_task_test.cpp)
  target_link_libraries(adaptive_task_test adaptive_bt_adaptive)

  # bt_run against its command-line contract (runs the built tool through its wrapper).
  add_test(NAME bt_run_cli_test
    COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/test/cli/bt_run_cli_test.sh ${CMAKE_BINARY_DIR}/bin/bt_run
            ${CMAKE_CURRENT_SOURCE_DIR}/test/cli)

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

    catkin_add_gtest(plugin_loading_test test/unit/plugin_loading_test.cpp)
    target_link_libraries(plugin_loading_test adaptive_bt_plugins GTest::gtest GTest::gtest_main)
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

    # The hardware nodelet in a manager: joint states, /clock, tf, the arm action.
    add_rostest_gtest(hardware_rostest test/integration/hardware_nodelet.test test/integration/hardware_rostest.cpp)
    target_include_directories(hardware_rostest PRIVATE ${CATKIN_DEVEL_PREFIX}/include)
    target_link_libraries(hardware_rostest ${catkin_LIBRARIES} GTest::gtest)
    add_dependencies(hardware_rostest adaptive_bt_nodelets ${PROJECT_NAME}_generate_messages_cpp)
    set_tests_properties(_ctest_adaptive_bt_rostest_test_integration_hardware_nodelet.test PROPERTIES
      ENVIRONMENT "ROS_PACKAGE_PATH=${CMAKE_CURRENT_SOURCE_DIR};ROS_HOME=${CMAKE_BINARY_DIR}/ros_home" TIMEOUT 300)

    # A rostest: the node library loaded by a ROS node under a master.
    add_rostest_gtest(plugin_rostest test/integration/plugin_loading.test test/integration/plugin_rostest.cpp)
    target_link_libraries(plugin_rostest adaptive_bt_plugins GTest::gtest)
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
    add_executable(bench_adaptive bench/bench_adaptive.cpp)
    target_link_libraries(bench_adaptive adaptive_bt_adaptive benchmark::benchmark)
    set_target_properties(bench_adaptive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endif()
endif()

#--------------------------------------------------------------------------------------- fuzz
if(ADAPTIVE_BT_FUZZ)
  add_executable(fuzz_adaptive_task test/fuzz/fuzz_adaptive_task.cpp)
  target_link_libraries(fuzz_adaptive_task adaptive_bt_adaptive)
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
  install(TARGETS adaptive_bt_core adaptive_bt_experience adaptive_bt_adaptive adaptive_bt_sim adaptive_bt_plugins
    adaptive_bt_nodelets
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
  install(TARGETS bt_run experience sim_demo RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(DIRECTORY core/include/ plugins/include/ conditions/include/ strategies/include/ sim/include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
  install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()
