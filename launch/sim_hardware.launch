<launch>
  <!-- The simulated robot in a nodelet manager: joint states, tf and /clock, the arm, gripper
       and base actions and the wrist camera on request, on the simulated time it publishes;
       with the perception and planning nodelets on the same scene (perceive_device,
       plan_motion) unless perception_planning:=false.
         roslaunch adaptive_bt sim_hardware.launch scene:=/abs/path/scene.yaml rtf:=1.0
       hardware:=pkg/Driver use_sim_time:=false runs a user's Hardware plugin on wall time instead
       (launch/bringup.launch sim:=false). -->
  <arg name="scene" default="$(find adaptive_bt)/config/scenes/needle_valve.yaml"/>
  <arg name="rtf" default="1.0"/>
  <arg name="manager" default="adaptive_bt_manager"/>
  <arg name="perception_planning" default="true"/>
  <arg name="hardware" default="adaptive_bt/SimHardware"/>
  <arg name="use_sim_time" default="true"/>
  <!-- SCHED_FIFO priority of the hardware's arm thread (the direct stop); 0: default scheduling -->
  <arg name="rt_priority" default="0"/>
  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="hardware" output="screen"
        args="load adaptive_bt/HardwareNodelet $(arg manager) --no-bond">
    <param name="hardware" value="$(arg hardware)"/>
    <!-- The scene is the simulator's: a driver of one's own gets none (it would refuse it). -->
    <param if="$(eval hardware == 'adaptive_bt/SimHardware')" name="scene" value="$(arg scene)"/>
    <param name="real_time_factor" value="$(arg rtf)"/>
    <param name="heartbeat_timeout_s" value="0.5"/>
    <param name="arm_thread_priority" value="$(arg rt_priority)"/>
  </node>
  <group if="$(arg perception_planning)">
    <node pkg="nodelet" type="nodelet" name="perception" output="screen"
          args="load adaptive_bt/PerceptionNodelet $(arg manager) --no-bond">
      <param name="scene" value="$(arg scene)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="planning" output="screen"
          args="load adaptive_bt/PlanningNodelet $(arg manager) --no-bond">
      <param name="scene" value="$(arg scene)"/>
    </node>
  </group>
</launch>
