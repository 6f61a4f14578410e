<library path="lib/libexplorer_sim_nodelet">
  <class name="explorer_sim/SimulatorNodelet" type="explorer_sim::SimulatorNodelet" base_class_type="nodelet::Nodelet">
    <description>Stage-style 2D simulator: Kobuki diff drive, planar lidar by ray casting, odometry, /clock.</description>
  </class>
</library>
