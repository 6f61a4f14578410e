<!-- Records what playback.launch and a later analysis need: the sensors and tf (/scan, /odom, /tf,
     /tf_static), the map (/map, /map_metadata) and the stack's status topics. Run it beside
     explore_robot.launch or explore_sim.launch; Ctrl-C (or the end of the launch it is included in)
     closes the bag.
       roslaunch explorer_bringup record.launch output:=<prefix or file> [prefix:=true]
         [extra_topics:="/topic1 /topic2"]
     prefix:=true (default): OUTPUT_<date-time>.bag; prefix:=false: exactly OUTPUT (.bag added when
     missing). -->
<launch>
  <arg name="output" default="$(optenv HOME /tmp)/explorer" doc="bag name prefix (prefix:=true) or file name"/>
  <arg name="prefix" default="true" doc="true: a date-time is appended to output; false: output is the file"/>
  <arg name="extra_topics" default="" doc="more topics to record, space-separated"/>
  <arg name="topics" value="/scan /odom /tf /tf_static /map /map_metadata /explorer/status /explorer/done
                            /frontiers/frontiers /planner/path /planner/stats /controller/status
                            /sim/contact_count /cmd_vel $(arg extra_topics)"/>

  <node if="$(arg prefix)" pkg="rosbag" type="record" name="recorder" output="screen"
        args="--output-prefix=$(arg output) $(arg topics)"/>
  <node unless="$(arg prefix)" pkg="rosbag" type="record" name="recorder" output="screen"
        args="--output-name=$(arg output) $(arg topics)"/>
</launch>
