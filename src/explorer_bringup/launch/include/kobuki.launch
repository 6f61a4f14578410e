<!-- The Kobuki base: kobuki_node/KobukiNodelet loaded into an existing nodelet manager, as
     kobuki_node's own minimal.launch does it (there in its own manager). Topics are brought to the
     REP-105 names the stack uses: odom, joint_states, and cmd_vel in. Included by
     explore_robot.launch. -->
<launch>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="manager" default="manager"/>
  <arg name="port" default="" doc="serial device; empty: device_port of kobuki.yaml (/dev/kobuki)"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>

  <node pkg="nodelet" type="nodelet" name="mobile_base" args="load kobuki_node/KobukiNodelet $(arg manager)"
        output="screen" required="true">
    <rosparam command="load" file="$(arg config_dir)/kobuki.yaml"/>
    <param if="$(eval port != '')" name="device_port" value="$(arg port)"/>
    <remap from="mobile_base/odom" to="odom"/>
    <remap from="mobile_base/joint_states" to="joint_states"/>
    <remap from="mobile_base/commands/velocity" to="$(arg cmd_vel_topic)"/>
  </node>
</launch>
