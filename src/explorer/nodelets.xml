<library path="lib/libexplorer_nodelet">
  <class name="explorer/ExplorationNodelet" type="explorer::ExplorationNodelet" base_class_type="nodelet::Nodelet">
    <description>The exploration loop: frontier goals to the planner's move_base action, progress, blacklist, completion report.</description>
  </class>
</library>
