# explorer_mapping (MappingNodelet): log-odds occupancy-grid mapper. Keys are the fields of
# explorer_mapping::MapperParams and MappingNodeParams; docs/mapping.md explains each.
# Frames (map_frame, odom_frame) come from the robot profile.

resolution: 0.05            # [m] cell size

# Inverse sensor model, natural log-odds l = ln(p / (1 - p)); unknown cells are at 0.
log_odds_hit: 0.4           # p = 0.60, added to the cell of a return (= -miss: walls keep their thickness)
log_odds_miss: -0.4         # p = 0.40, added to each cell a beam passes through
log_odds_min: -2.0          # p = 0.12, clamp
log_odds_max: 3.5           # p = 0.97, clamp
log_odds_occupied: 0.62     # p = 0.65: published as 100 above
log_odds_free: -1.4         # p = 0.20: published as 0 below; -1 in between

# Bounds: a growing map starting at this box (fixed bounds with grow: false).
grow: true
origin_x: -10.0             # [m] lower-left corner; the cell lattice stays on it when growing
origin_y: -10.0             # [m]
width: 20.0                 # [m]
height: 20.0                # [m]
grow_margin: 5.0            # [m] added beyond what is needed when growing
max_size: 400.0             # [m] the map never grows beyond this width/height

# Ranges (REP-117): NaN, -inf and r < range_min are skipped.
max_range: 0.0              # [m] returns beyond are cleared up to here, no hit; 0: the scan's range_max
clear_no_return: false      # +inf or r >= range_max: clear free space (off: glass and black surfaces return nothing)
no_return_clear_range: 5.0  # [m] how far such beams clear when clear_no_return
grazing_margin: 1.0         # [cells] over the last 1 cell / tan(a) of a beam that grazes its surface
                            # (angle a < 30 deg, the surface from its neighbours' returns), the cells
                            # the surface crosses get no miss: the beams that skim a thin wall do not
                            # erase it; 0: off

# Scan-to-map matching (docs/mapping.md, "Scan matching"): each scan is matched against the map
# (correlative search, coarse to fine) before it is integrated, and map -> odom on /tf is the
# correction. false: odometry alone and a static identity map -> odom, exactly as before.
# explore_sim.launch and scripted_mapping.launch turn it off when the simulator's odometry is
# perfect (no odom_noise:=): there matching can only add error.
scan_matching: true
match_linear_window: 0.2       # [m] search +- this around the odometry prediction along x and y
match_angular_window: 0.2      # [rad] and +- this around its heading
match_angular_step: 0.0        # [rad] 0: the step that moves the farthest return by one cell
match_levels: 4                # lookup tables of 1, 2, 4, 8 cells (branch and bound); 1: exhaustive
match_min_score: 0.45          # mean hit probability of the returns needed to accept a match
match_min_points: 20           # fewer usable returns: integrated at the odometry prediction
match_max_range: 0.0           # [m] returns beyond are not matched; 0: all below range_max
match_unknown_probability: 0.1 # hit probability given to cells never observed
match_translation_prior_weight: 3.0  # [1/m] motion prior of the search: scores x exp(-(3 d)^2 - (1 a)^2),
match_rotation_prior_weight: 1.0     # [1/rad] d, a the offset from the prediction (keeps odometry along corridors)
match_refine: true             # refine the search's pose on the bicubic-interpolated map (Ceres)
match_refine_translation_weight: 1.0 # [1/m] pull of the refinement towards the predicted position
match_refine_rotation_weight: 10.0   # [1/rad] and heading
match_refine_max_iterations: 20
motion_min_translation: 0.1    # [m] a scan is used only after this much motion ...
motion_min_rotation: 0.1       # [rad] ... or this much rotation ...
motion_max_interval: 5.0       # [s] ... or this long (a standing robot integrates once per interval)
map_to_odom_rate: 20.0         # [Hz] map -> odom on /tf (scan_matching only)
transform_tolerance: 0.1       # [s] map -> odom is stamped this far ahead, as gmapping/amcl do

# ROS side
publish_map_to_odom: true   # we are the map source: map -> odom (static identity, or the scan-matching
                            # correction); false: a SLAM/localizer provides it (needs scan_matching false)
map_rate: 2.0               # [Hz] /map publications (only when changed)
scan_queue_size: 100        # scans held waiting for tf (bag playback)
save_path: map              # default base path of ~save_map (relative to the node's working directory)
