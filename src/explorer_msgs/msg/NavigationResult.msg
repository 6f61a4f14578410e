# Typed outcome of one navigation goal of the planner (move_base action or move_base_simple/goal),
# published once when the goal ends. move_base's own result carries no code; this one does.
Header header
time goal_stamp                     # target_pose.header.stamp of the goal it belongs to
uint8 SUCCEEDED = 0
uint8 GOAL_INVALID = 1              # in an obstacle, off the map, or not finite
uint8 START_INVALID = 2             # the robot stands where no path can start
uint8 NO_SOLUTION = 3               # no path within the planner's budget (replans included)
uint8 BLOCKED = 4                   # the controller stopped before an obstacle on the path
uint8 CONTROLLER_FAILED = 5         # the controller stood still on bad input beyond its patience
uint8 PREEMPTED = 6                 # replaced by a newer goal
uint8 CANCELED = 7
uint8 NO_MAP = 8
uint8 code
string message
