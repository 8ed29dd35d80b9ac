<?xml version="1.0"?>
<package format="3">
  <name>adaptive_bt</name>
  <version>0.1.0</version>
  <description>
    Adaptive behavior trees for effort-sensitive manipulation (Cloete, Merkt, Havoutis,
    "Adaptive Manipulation using Behavior Trees"): a behavior-tree engine with
    BehaviorTree.CPP 4.10 semantics, strategy selection from experience, a condition monitor,
    and a physically grounded simulation of a Unitree Z1 on a quadruped base.
  </description>
  <maintainer email="dev@adaptive-bt.local">adaptive_bt developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>pluginlib</depend>
  <depend>nodelet</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_msgs</depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- tinyxml2: the reference the engine's own XML reader is tested against (tests only). -->
  <test_depend>tinyxml2</test_depend>
  <depend>sqlite3</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <!-- Perception (ROS-free libraries): the Makefile installs Debian's libapriltag-dev and only the
       core and imgproc parts of OpenCV (libopencv-core-dev, libopencv-imgproc-dev). -->
  <depend>apriltag</depend>
  <depend>libopencv-dev</depend>
  <!-- Motion planning (planning/); OMPL's CMake config links these Boost libraries. -->
  <depend>ompl</depend>
  <depend>libfcl-dev</depend>
  <depend>boost</depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <adaptive_bt plugin="${prefix}/plugin_description.xml"/>
    <nodelet plugin="${prefix}/plugin_description.xml"/>
  </export>
</package>
