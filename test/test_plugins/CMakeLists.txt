cmake_minimum_required(VERSION 3.16)
project(adaptive_bt_test_plugins CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Built against adaptive_bt's devel (or install) space exactly as an integrator's package is.
find_package(catkin REQUIRED COMPONENTS adaptive_bt pluginlib roscpp std_srvs)
catkin_package()
include_directories(${catkin_INCLUDE_DIRS})

add_library(adaptive_bt_test_plugins src/counter_nodes.cpp src/scripted_strategy.cpp src/scripted_hardware.cpp
  src/simulated_force_sensor_provider.cpp src/press_strategy.cpp src/force_reached_condition.cpp)
target_link_libraries(adaptive_bt_test_plugins ${catkin_LIBRARIES})
