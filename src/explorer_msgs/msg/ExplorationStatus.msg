# Exploration loop state, published at 1 Hz (and latched on completion).
Header header
uint8 WAITING = 0                   # for the map and tf
uint8 SELECTING = 1
uint8 PLANNING = 2
uint8 FOLLOWING = 3
uint8 RECOVERING = 4
uint8 PAUSED = 5
uint8 COMPLETE = 6
uint8 FAILED = 7
uint8 STOPPED = 8
uint8 state
string outcome                      # typed outcome: running, complete, no_frontiers, all_blacklisted, planner_failed, blocked, no_progress, stalled, cut_off, max_time, stopped
geometry_msgs/PoseStamped goal
uint32 frontiers_left
float64 known_area                  # [m2]
float64 known_free_area             # [m2]
float64 distance_travelled          # [m]
float64 elapsed_time                # [s]
uint32 replans
uint32 failures
