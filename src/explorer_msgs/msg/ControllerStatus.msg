# State of the path-following controller, published at the control rate.
Header header
uint8 IDLE = 0
uint8 TRACKING = 1
uint8 ROTATING = 2                  # turning in place towards the path
uint8 FINAL_TURN = 3                # at the goal position, turning to the goal heading
uint8 REACHED = 4
uint8 BLOCKED = 5                   # an obstacle on the commanded arc; stopped
uint8 FAILED = 6                    # bad input (stale odometry, NaN, path in an unknown frame)
uint8 OVERRIDDEN = 7                # another node publishes cmd_vel (teleop): no command is sent
                                    # until it has been quiet for ~override_timeout; the path is kept
uint8 state
time path_stamp                     # header.stamp of the path this status is about (zero: no path);
                                    # a status belongs to that path, never to the one before it
float64 progress                    # fraction of the path length covered, 0..1
float64 cross_track_error           # [m]
float64 distance_to_goal            # [m] along the path
float64 linear_velocity             # commanded [m/s]
float64 angular_velocity            # commanded [rad/s]
string speed_limit                  # TRACKING: what set linear_velocity: cruise | curvature | proximity |
                                    # heading | approach | braking | turn_rate | acceleration; else empty
string message
