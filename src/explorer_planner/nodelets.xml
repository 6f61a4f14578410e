<library path="lib/libexplorer_planner_nodelet">
  <class name="explorer_planner/PlannerNodelet" type="explorer_planner::PlannerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Dubins RRT* global planner: move_base action, ~plan service, ~path, ~tree, ~stats.</description>
  </class>
</library>
