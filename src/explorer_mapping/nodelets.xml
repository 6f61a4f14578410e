<library path="lib/libexplorer_mapping_nodelet">
  <class name="explorer_mapping/MappingNodelet" type="explorer_mapping::MappingNodelet" base_class_type="nodelet::Nodelet">
    <description>
      Log-odds occupancy-grid mapper: integrates scan with the laser pose from tf, publishes a latched
      map (-1/0/100) and map_metadata, optionally map -> odom (identity), and saves the map on ~save_map.
    </description>
  </class>
</library>
