<library path="lib/libexplorer_controller_nodelet">
  <class name="explorer_controller/ControllerNodelet" type="explorer_controller::ControllerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Adaptive pure pursuit: follows nav_msgs/Path, publishes cmd_vel, stops before obstacles.</description>
  </class>
</library>
