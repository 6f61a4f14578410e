# Frontier detection and goal selection (explorer_frontiers/FrontierNodelet). Keys = FrontierParams
# fields (include/explorer_frontiers/frontier_params.h); robot_radius comes from the robot profile.

# Map interpretation: occupancy in [0, free_max] is free, in [occupied_min, 100] an obstacle, so
# probabilistic SLAM maps (gmapping, slam_toolbox, cartographer) work.
free_max: 25
occupied_min: 65

# Detection: obstacles dilated by robot_radius + inflation_margin; a free cell with an unknown
# neighbour (4 or 8) outside the dilated obstacles is a frontier cell.
inflation_margin: 0.04       # [m] = the planner's narrow_safety_margin: a frontier is reachable when
                             # the planner can get there at all (through a 0.5 m door too)
neighbourhood: 8

# Clustering (8-connected) and viewpoints.
min_frontier_length: 0.5     # [m] shorter clusters are noise, or slots the robot cannot see into (explore_lite: 0.75)
max_frontier_extent: 3.0     # [m] longer clusters are split into several goals
narrow_frontiers: true       # a shorter cluster whose frontier goes on through the dilated obstacles
                             # to min_frontier_length (a 0.5-0.7 m door) is a narrow frontier ...
min_narrow_gain: 2.0         # [m2] ... kept when reachable and its viewpoint sees this much unknown;
narrow_standoff: 0.4         # [m] its viewpoint this far in front of it: looked through, not entered
viewpoint_search_radius: 1.0 # [m] search for a reachable viewpoint around the median cell
viewpoint_margin: 0.10       # [m] = the planner's safety_margin: a viewpoint without robot_radius + this of
                             # known free cells around it (a 0.5 m slot beside a desk) moves to the nearest
                             # place within the search radius that has them and sees the median cell over
                             # free cells: looked into, not entered (none there: it stays); 0: off

# Information gain: unknown cells seen from the viewpoint by gain_rays rays up to sensor_range.
sensor_range: 4.0            # [m]
gain_rays: 90
gain_closes_gaps: true       # unknown runs of at most gain_wall_gap between two obstacle cells of a
gain_wall_gap: 2.0           # [m] row or column stop the rays: an unseen stretch of wall (behind a
                             # desk against it) does not let them out. Not an opening: a run with a
                             # free cell beside it, or stacked on such a run (a door in a thick wall)

# Selection: nearest | farthest | combined (paper's comparison) | tour; combined cost =
# w_dist * path [m] + w_orient * heading change [rad] - w_gain * gain [m^2] - w_size * length [m];
# tour cost = w_dist * (path + the shortest open tour from there through all other selectable
# frontiers, on path distances) + w_orient * heading change: a tour's first stop.
strategy: combined
w_dist: 1.0
w_orient: 0.5
w_gain: 0.1
w_size: 0.0
min_distance: 1.0            # [m] frontiers at least this far (path) are preferred
hysteresis_margin: 0.5       # keep the previous goal unless another is cheaper by this much
hysteresis_radius: 0.5       # [m] frontiers within this of the previous goal count as the same
tour_max_frontiers: 40       # tour: through this many, the nearest (one wavefront each); the rest rank after
leftover_gain: 0.0           # [m2] combined: a frontier showing at most this (a corner, a closet) that the best
                             # goal would leave behind is taken first when that costs at most ...; 0 = off
                             # (4 and 4 m: no better on the 75-run corpus, docs/RESULTS.md)
leftover_detour: 4.0         # [m] ... this much more path (docs/frontiers.md, "Selection")

# Nodelet only.
map_frame: map
base_frame: base_footprint
publish_cells: false         # fill Frontier.cells in ~frontiers (large messages)
