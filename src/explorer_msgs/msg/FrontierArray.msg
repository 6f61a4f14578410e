# All frontier clusters of one map update, ranked by cost (best first).
Header header
explorer_msgs/Frontier[] frontiers
int32 selected                      # index of the chosen goal in frontiers, -1 when none
string strategy                     # nearest | farthest | combined
uint32 frontier_cells               # frontier cells before clustering
float64 compute_time                # [s] detection + clustering + selection
float64 reachable_area              # [m2] cells the robot can reach from where it stands (the wavefront); -1 when not computed
