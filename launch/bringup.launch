<launch>
  <!-- The robot in one nodelet manager: the hardware (simulated by default), perception,
       planning and the executor, which runs `tree` on RunTask goals (/executor/run_task;
       build/bin/run_task sends one). Every task launch file includes this one
       (launch/needle_valve_tighten.launch).
         roslaunch adaptive_bt bringup.launch tree:=/abs/path/tree.xml device:=needle_valve
       Arguments:
         tree              the tree document (BT.CPP v4 XML) the executor serves
         scene             the scene the simulator, perception and planning share
         device            the valve whose rotation the executor measures through the grasped
                           wrist (adaptive_bt/WristDeviceStateProvider); "" for none
         experience        the SQLite experience store (kept across runs)
         real_time_factor  simulated seconds per wall second (sim:=true)
         record            true: a rosbag of the run's topics, one per launch: `bag` is the
                           prefix, rosbag adds the start time (bag_2026-12-15-11-28-04.bag)
         sim               false: no simulator and no /clock; name your Hardware plugin in
                           `hardware` (none for the real Z1 ships here): refused without it
         hardware          the Hardware plugin's lookup name, with sim:=false only (the
                           simulator, adaptive_bt/SimHardware, with sim:=true: another is refused)
         plugins           node libraries and adaptive plugins to load by lookup name, a list
         run               the experience store's run name for these trials
         rt_priority       0 (default): default scheduling; 1-99: SCHED_FIFO for the executor's
                           tick thread and the hardware's arm thread, the stop path (needs
                           CAP_SYS_NICE or an rtprio limit, else a warning; docs/performance.md) -->
  <arg name="tree"/>
  <arg name="scene" default="$(find adaptive_bt)/config/scenes/needle_valve.yaml"/>
  <arg name="device" default=""/>
  <arg name="experience" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/adaptive_bt_experience.db')"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(eval optenv('ROS_HOME', env('HOME') + '/.ros') + '/adaptive_bt_run')"/>
  <arg name="sim" default="true"/>
  <arg name="hardware" default=""/>
  <arg name="plugins" default="[]"/>
  <arg name="run" default="bringup"/>
  <arg name="manager" default="adaptive_bt_manager"/>
  <arg name="rt_priority" default="0"/>

  <!-- Refused before anything starts (roslaunch exits 1): sim:=false without hardware:=, and a
       hardware:= driver other than the simulator with sim:=true. roslaunch has no tag that
       fails; an arg that does not exist stops it with "[FILE] requires the 'NAME' arg to be
       set", so NAME, looked up by $(eval arg(...)), carries what to pass. -->
  <param if="$(eval not sim and hardware == '')" name="refused_sim_false_without_hardware"
         value="$(eval arg('hardware:=PKG/CLASS (sim:=false starts no simulator: pass the lookup name of your Hardware plugin; no driver for the real Z1 ships here)'))"/>
  <param if="$(eval sim and hardware not in ('', 'adaptive_bt/SimHardware'))" name="refused_hardware_with_sim"
         value="$(eval arg('sim:=false (hardware:=' + str(hardware) + ' names a driver, and sim:=true runs the simulator, adaptive_bt/SimHardware: pass sim:=false with your driver, or leave hardware:= out to simulate)'))"/>

  <!-- The manager, the hardware, perception and planning. -->
  <include file="$(find adaptive_bt)/launch/sim_hardware.launch">
    <arg name="scene" value="$(arg scene)"/>
    <arg name="rtf" value="$(arg real_time_factor)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="use_sim_time" value="$(arg sim)"/>
    <arg name="hardware" value="$(eval hardware if hardware else 'adaptive_bt/SimHardware')"/>
    <arg name="rt_priority" value="$(arg rt_priority)"/>
  </include>

  <!-- The executor: perception and planning built in (it takes goals once both are up), the
       valve's rotation from the grasped wrist. -->
  <node pkg="nodelet" type="nodelet" name="executor" output="screen"
        args="load adaptive_bt/ExecutorNodelet $(arg manager) --no-bond">
    <param name="tree" value="$(arg tree)"/>
    <param name="experience" value="$(arg experience)"/>
    <param name="run" value="$(arg run)"/>
    <rosparam param="plugins" subst_value="true">$(arg plugins)</rosparam>
    <param name="wait_for_perception_planning" value="true"/>
    <param name="tick_thread_priority" value="$(arg rt_priority)"/>
    <rosparam if="$(eval device != '')" param="resource_providers">
      [{name: device_state, type: adaptive_bt/WristDeviceStateProvider}]</rosparam>
    <param if="$(eval device != '')" name="device_state/device" value="$(arg device)"/>
    <param if="$(eval device != '')" name="device_state/scene" value="$(arg scene)"/>
  </node>

  <!-- What an operator wants to replay: the robot, the executor's view and the goals. -->
  <node if="$(arg record)" pkg="rosbag" type="record" name="record" output="screen"
        args="-o $(arg bag) /clock /joint_states /tf /heartbeat /hardware/fault /hardware/damage_events
              /perceived_devices /executor/status /executor/tree_state /executor/events
              /executor/run_task/goal /executor/run_task/feedback /executor/run_task/result
              /executor/run_task/cancel /executor/run_task/status /arm/stop /hardware/arm_stops"/>
</launch>
