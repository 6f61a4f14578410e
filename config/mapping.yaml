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

# ROS side
publish_map_to_odom: true   # we are the map source: static identity map -> odom; false: SLAM provides it
map_rate: 2.0               # [Hz] /map publications (only when changed)
scan_queue_size: 100        # scans held waiting for tf (bag playback)
save_path: map              # default base path of ~save_map (relative to the node's working directory)
