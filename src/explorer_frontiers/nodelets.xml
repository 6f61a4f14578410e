<library path="lib/libexplorer_frontiers_nodelet">
  <class name="explorer_frontiers/FrontierNodelet" type="explorer_frontiers::FrontierNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Frontier detection and goal selection on the latest map: publishes ~frontiers (FrontierArray)
      and ~markers (MarkerArray); services ~get_frontiers and ~blacklist.
    </description>
  </class>
</library>
