<?xml version="1.0"?>
<package format="3">
  <name>adaptive_bt_test_plugins</name>
  <version>0.1.0</version>
  <description>Test-only plugin package: a node library, strategies, conditions, a resource provider for the executor and a scripted Hardware backend, built separately from adaptive_bt and loaded by name.</description>
  <maintainer email="dev@adaptive-bt.local">adaptive_bt developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>adaptive_bt</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>std_srvs</depend>
  <export>
    <adaptive_bt plugin="${prefix}/plugins.xml"/>
  </export>
</package>
