# One frontier cluster and the goal (viewpoint) from which to explore it. Map frame.
uint32 id
geometry_msgs/Pose viewpoint        # goal pose; the heading faces the frontier
geometry_msgs/Point centroid        # mean of the cluster's cells
uint32 size                         # frontier cells in the cluster
float64 length                      # frontier length [m] (size x resolution)
float64 information_gain            # unknown cells visible from the viewpoint within sensor range
float64 path_distance               # grid path length from the robot [m]; -1 when unreachable
float64 heading_change              # |turn| the robot needs to face the viewpoint [rad]
float64 cost                        # selection cost (lower is better)
bool reachable
bool blacklisted                    # near a goal that failed recently: never selected
geometry_msgs/Point[] cells         # the cluster's cell centres (only when publish_cells is set)
