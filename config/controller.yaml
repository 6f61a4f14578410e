# Adaptive pure pursuit controller (explorer_controller/ControllerNodelet), Kobuki defaults.
# Keys are the fields of explorer_controller::ControllerParams plus the nodelet's own (last block).
# Velocity/acceleration limits and robot_radius come from the robot profile
# (config/turtlebot2_kobuki.yaml), loaded into the same private namespace.

# Pure pursuit: lookahead = lookahead_time * v, clamped [m]
desired_linear_velocity: 0.3      # [m/s] cruise; the paper drove slowly for good lidar maps
lookahead_time: 1.2               # [s]
min_lookahead: 0.25               # [m]
max_lookahead: 0.9                # [m]
blocked_min_lookahead: 0.1        # [m] arc blocked (corner cut at a jamb): nearer carrots, halving down to this
progress_search_distance: 1.0     # [m] projection window ahead of the progress

# Speed regulation (Nav2 Regulated Pure Pursuit + the paper's heading-error adaptation)
regulated_min_radius: 0.9         # [m] slower on arcs tighter than this
heading_slowdown_angle: 1.2       # [rad] speed x (1 - |heading error| / this)
obstacle_slowdown_clearance: 0.10 # [m] slower where the arc ahead passes a scan point closer than this to
                                  # the robot edge, and closer than it is now (a wall alongside: no slowdown);
                                  # the planner's safety_margin: a path followed as planned is not slowed
obstacle_slowdown_approach: 0.02  # [m] ... fully once the arc closes in by this much (lidar noise)
min_regulated_velocity: 0.05      # [m/s]
approach_distance: 0.4            # [m] slow down over the last stretch
min_approach_velocity: 0.05       # [m/s]

# Rotation in place (differential drive)
rotate_to_heading_threshold: 0.785  # [rad] angle to the lookahead point above which it turns in place
rotate_exit_threshold: 0.3          # [rad] back to driving below this
rotate_gain: 2.0                    # [1/s]
min_rotate_velocity: 0.25           # [rad/s]
max_rotate_velocity: 1.5            # [rad/s]

# Goal
xy_goal_tolerance: 0.05   # [m]
use_goal_yaw: true        # turn to the last pose's heading at the goal
yaw_goal_tolerance: 0.1   # [rad]

# Safety: robot disc (robot_radius + collision_margin) swept along the commanded arc
collision_horizon: 1.5        # [s] x desired speed = arc length checked ...
min_collision_distance: 0.35  # [m] ... at least
collision_margin: 0.03        # [m]
collision_step: 0.025         # [m]
stop_distance: 0.05           # [m] blocked when contact on the arc is this close
resume_distance: 0.05         # [m] extra free distance needed to leave BLOCKED
use_map_collision: true       # also check the map's occupied cells (when a map is subscribed)
map_occupied_threshold: 65

# Recovery paths (escape moves of the exploration loop, on escape_path): the robot is already
# inside the usual margin there
recovery_collision_margin: 0.01  # [m] added to robot_radius
recovery_velocity: 0.1           # [m/s]
recovery_approach_tolerance: 0.03 # [m] an obstacle blocks once the arc brings it this much closer
                                  # (3 sigma of the lidar's noise: points beside the robot jitter)

# Nodelet
control_rate: 20.0     # [Hz] cmd_vel and status
odom_timeout: 0.5      # [s] older odometry: stop
scan_timeout: 0.5      # [s] older scan: stop (when require_scan)
require_scan: true     # refuse to drive without a recent scan
use_map: false         # subscribe `map` for the collision check
override_timeout: 2.0  # [s] cmd_vel from another node (teleop) silences the controller until it has
                       # been quiet this long; it reports OVERRIDDEN meanwhile (0: never yield)
odom_check_distance: 0.3 # [m] odometry that stays put over this much commanded travel while the
                         # scan changes is frozen: stop, FAILED with what was seen (0: no check)
odom_freeze_hold: 5.0    # [s] ... then try again
