# Statistics of one planning query.
Header header
uint8 status                        # explorer_msgs/PlanPath status codes
uint32 iterations
uint32 tree_nodes
float64 planning_time               # [s]
float64 first_solution_time         # [s], -1 when none was found
float64 cost                        # path length [m] before post-processing
float64 final_length                # path length [m] after post-processing
float64 lower_bound                 # Dubins distance start->goal ignoring obstacles [m]
