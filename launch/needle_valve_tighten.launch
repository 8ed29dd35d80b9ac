<launch>
  <!-- The needle valve tightened from an unknown tightness on the simulated robot: the wrist
       strategies of trees/tasks/needle_valve_tighten_wrist.xml perceive the valve, plan the
       approach and grasp it themselves, twist, regrasp. Start it, then send the goal:
         roslaunch adaptive_bt needle_valve_tighten.launch real_time_factor:=2
         build/bin/run_task main
       (`make run` does both: tools/run_demo.sh). The other arguments are bringup.launch's. -->
  <arg name="scene" default="$(find adaptive_bt)/config/scenes/needle_valve.yaml"/>
  <arg name="experience" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/adaptive_bt_experience.db')"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/needle_valve_tighten')"/>
  <arg name="plugins" default="[]"/>
  <arg name="run" default="needle_valve_tighten"/>
  <arg name="sim" default="true"/>
  <arg name="hardware" default=""/>
  <arg name="rt_priority" default="0"/>
  <arg name="manager" default="adaptive_bt_manager"/>
  <include file="$(find adaptive_bt)/launch/bringup.launch">
    <arg name="tree" value="$(find adaptive_bt)/trees/tasks/needle_valve_tighten_wrist.xml"/>
    <arg name="scene" value="$(arg scene)"/>
    <arg name="device" value="needle_valve"/>
    <arg name="experience" value="$(arg experience)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="plugins" value="$(arg plugins)"/>
    <arg name="run" value="$(arg run)"/>
    <arg name="sim" value="$(arg sim)"/>
    <arg name="hardware" value="$(arg hardware)"/>
    <arg name="rt_priority" value="$(arg rt_priority)"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>
</launch>
