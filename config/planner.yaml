# explorer_planner (PlannerNodelet / DubinsPlanner). Keys = PlannerParams fields; see docs/planner.md.
# robot_radius comes from the robot profile (turtlebot2_kobuki.yaml), loaded into the same namespace.
turning_radius: 0.2          # [m] Dubins minimum turning radius (paper: 0.2 passes sharp turns, 0.4 fails)
safety_margin: 0.10          # [m] clearance beyond robot_radius (room for pure pursuit cutting corners)
narrow_safety_margin: 0.04   # [m] kept when no path keeps safety_margin (0.5 m doors for the 0.354 m Kobuki)
narrow_detour_ratio: 1.5     # a full-margin path this many times the lower bound is planned narrow too; the narrow one wins if this many times shorter (0: off)
keep_margin_slack: 0.05      # [m] a followed path is blocked only inside (its margin - this): one cell of noise at a jamb is no reroute
free_max: 25                 # occupancy <= free_max is free (SLAM maps publish probabilities)
occupied_min: 65             # occupancy >= occupied_min is an obstacle
unknown_policy: free         # free | forbidden | near_start
unknown_start_radius: 0.5    # [m] near_start: unknown allowed this close to the start
start_escape_radius: 1.0     # [m] clearance relaxed to the start's own within this radius of the start (out of a slot beside a desk)
goal_tolerance: 0.1          # [m] goal position tolerance
goal_search_radius: 0.3      # [m] an invalid goal (too close to a wall) moves to the nearest valid position this close
goal_bias: 0.05              # RRT* goal sampling probability
range: 3.0                   # [m] RRT* maximum extension (long edges cross rooms; checks skip open space)
rewire_factor: 1.1           # RRT* k-nearest rewiring factor (>= 1)
max_iterations: 5000         # RRT* stops at max_iterations ...
time_budget: 2.0             # [s] ... or at the time budget, whichever first
early_stop_ratio: 0.02       # stop once the cost is within 2% of the Dubins lower bound (0: never)
improve_iterations: 300      # once the goal is reached, stop after this many more iterations (0: off)
# Long queries across the building keep searching up to 5000 iterations or 2 s; once the goal is
# reached, 300 more iterations polish the path (the guide chain reaches the goal within about 20
# iterations, and at 500 iterations the length is within 1.5 % of the best known, docs/planner.md),
# instead of spending the whole budget. (These three were set by stack.launch until issue #12.)
seed: 1                      # RNG seed (reproducible queries)
guide_bias: 0.5              # grid A* guide: first samples along it (doors, mazes), then half the samples near it
start_headings: 8            # tree roots at 8 headings on the start (the robot turns in place first)
shortcut_attempts: 150       # random Dubins shortcuts after vertex reduction
preferred_clearance: 0.2     # [m] beyond robot_radius + safety_margin: post-processing pays for clearance below it ...
clearance_weight: 5.0        # [1/m] ... this much length per metre driven per metre lacking (a shortcut along a wall must save more than it costs)
path_spacing: 0.05           # [m] spacing of the published poses
controller_patience: 10.0    # [s] the controller may stand still on stale sensors this long before the goal is aborted
