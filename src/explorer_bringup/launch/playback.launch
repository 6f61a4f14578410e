<!-- Mapping and frontiers from a recorded bag: `rosbag play (clock)` into the mapper and the frontier
     detector (and RViz), with use_sim_time. The bag needs a LaserScan topic and the tf odom -> base
     frame -> laser (/tf, /tf_static); record.launch writes such bags.
       roslaunch explorer_bringup playback.launch bag:=<file.bag> [rate:=1] [start:=0] [rviz:=true]
         [scan_topic:=/scan] [odom_topic:=/odom] [base_frame:=base_footprint] [odom_frame:=odom]
         [map_to_odom:=true] [urdf:=false] [exit_at_end:=false]
     A bag with another robot's names, e.g. a Pioneer with a localizer running while it was recorded:
       scan_topic:=/base_scan base_frame:=base_link map_to_odom:=false
     (map_to_odom:=false: the bag's own map -> odom is used instead of our scan matching's correction,
     and matching is off; use it too for a bag recorded with an external SLAM). Only the scan, odom and tf topics are played. The map is
     saved with `rosservice call /mapping/save_map` (explorer_msgs/SaveMap). -->
<launch>
  <arg name="bag" doc="the bag file to play"/>
  <arg name="rate" default="1.0" doc="playback speed factor"/>
  <arg name="start" default="0.0" doc="[s] offset into the bag to start from"/>
  <arg name="delay" default="1.0" doc="[s] wait after advertising, so that subscribers connect first"/>
  <arg name="scan_topic" default="/scan" doc="the bag's LaserScan topic (played as /scan)"/>
  <arg name="odom_topic" default="/odom" doc="the bag's Odometry topic (played as /odom)"/>
  <arg name="map_frame" default="map"/>
  <arg name="odom_frame" default="odom"/>
  <arg name="base_frame" default="base_footprint" doc="the bag's robot base frame"/>
  <arg name="map_to_odom" default="true" doc="false: the bag carries map -> odom (a localizer's); scan matching then stays off"/>
  <arg name="scan_matching" default="" doc="true | false overrides mapping.yaml's scan_matching (true needs map_to_odom true); empty: mapping.yaml's"/>
  <arg name="urdf" default="false" doc="true: our URDF's frames (base_footprint -> laser) for a bag without them"/>
  <arg name="exit_at_end" default="false" doc="true: the launch ends when the bag has been played"/>
  <arg name="extra_topics" default="" doc="more of the bag's topics to play, space-separated"/>
  <arg name="rviz" default="false"/>
  <arg name="config_dir" default="$(find explorer_bringup)/config"/>
  <arg name="robot_profile" default="$(arg config_dir)/turtlebot2_kobuki.yaml"/>
  <arg name="strategy" default="" doc="frontier selection: nearest | farthest | combined | tour; empty: frontiers.yaml's"/>
  <arg name="results_dir" default="$(optenv HOME /tmp)/explorer_results" doc="where ~save_map writes by default"/>

  <param name="/use_sim_time" value="true"/>

  <!-- Only the sensors and tf are played, under the names the stack uses (a remap to itself is
       harmless): a /map in the bag (record.launch records one) would fight with our mapper's. -->
  <node pkg="rosbag" type="play" name="player" output="screen" required="$(arg exit_at_end)"
        args="--clock --rate $(arg rate) --start $(arg start) --delay $(arg delay) $(arg bag)
              $(arg scan_topic):=/scan $(arg odom_topic):=/odom
              --topics $(arg scan_topic) $(arg odom_topic) /tf /tf_static $(arg extra_topics)"/>

  <group if="$(arg urdf)">
    <param name="robot_description" textfile="$(find explorer_bringup)/urdf/turtlebot2.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  </group>

  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"/>

  <node pkg="nodelet" type="nodelet" name="mapping" args="load explorer_mapping/MappingNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/mapping.yaml"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="odom_frame" value="$(arg odom_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="publish_map_to_odom" value="$(arg map_to_odom)"/>
    <param if="$(eval scan_matching != '')" name="scan_matching" value="$(arg scan_matching)"/>
    <!-- The bag's map -> odom is the correction: our matching (mapping.yaml's default) stays off. -->
    <param if="$(eval scan_matching == '' and not map_to_odom)" name="scan_matching" value="false"/>
    <param name="save_path" value="$(arg results_dir)/map"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="frontiers" args="load explorer_frontiers/FrontierNodelet manager"
        output="screen" required="true">
    <rosparam command="load" file="$(arg robot_profile)"/>
    <rosparam command="load" file="$(arg config_dir)/frontiers.yaml"/>
    <param if="$(eval strategy != '')" name="strategy" value="$(arg strategy)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find explorer_bringup)/rviz/explorer.rviz"/>
</launch>
