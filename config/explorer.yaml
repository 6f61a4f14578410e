# explorer/ExplorationNodelet: the exploration loop (keys = explorer::LoopParams + the nodelet's own).
rate: 2.0                     # [Hz] loop steps
autostart: true               # start when the map and tf arrive (else call ~start)
return_to_start: false        # drive back to the start pose when exploration is complete
recovery: true                # after a blocked goal, a short escape move away from the obstacle first
checkpoint_period: 30.0       # [s] map + report written every period while exploring (outcome
                              # running), and on shutdown (outcome stopped); 0: only at the end

blacklist_radius: 0.6         # [m] around a goal that failed
blacklist_duration: 180.0     # [s]; 0 = for ever
progress_timeout: 25.0        # [s] without progress (new known area, or approach to the goal beyond the
                              # closest ever): give the goal up; re-selecting a place is no progress
min_progress: 0.25            # [m] approach that counts
min_gain_area: 0.5            # [m2] newly known area that counts
stall_timeout: 60.0           # [s] no progress at all while frontiers remain: stall recovery (goal
                              # blacklisted, escape move, another frontier); 0: off
max_stalls: 3                 # stall recoveries in a row, then the exploration ends as stalled
switch_back_block: 60.0       # [s] a goal given up for a better one is not switched back to meanwhile
reached_radius: 0.5           # [m] a success counts as a visit only with the robot this close; goals this
                              # close are one place for the closest-approach memory (progress_timeout)
min_frontier_gain: 0.5        # [m2] a frontier that would show less unknown area is not worth a visit
                              # (slot behind a chair leg): no goal, no bar to completion; 0: off
frontier_match_radius: 1.0    # [m] the goal's frontier still exists if one lies this close
switch_margin: 1.0            # cost units a new frontier must beat the current one by, and
switch_fraction: 0.25         # this share of the current goal's cost (the larger margin applies)
min_switch_interval: 5.0      # [s] between voluntary goal switches
max_time: 0.0                 # [s] of exploration; 0 = no limit (the launch files set it)
max_consecutive_failures: 12  # then end with the last failure's outcome
blacklist_retries: 2          # only blacklisted frontiers left: clear the blacklist, try again (this often)
unreachable_retries: 1        # only unreachable frontiers left: escape move + fresh look this often before complete
cut_off_share: 0.5            # ... and the robot can reach less than this share of the most it could: cut off
                              # (the map closed the way it came); 0: off
cut_off_retries: 4            # cut off: this many more moves, 2, 4, 8, 16 m back the way it came; then cut_off
exhausted_radius: 0.5         # [m] a frontier whose viewpoint is this close to a goal already reached
                              # is exhausted (seen from there as well as it can be): skipped; 0: off

# boundary: [x1, y1, x2, y2, x3, y3, ...]  # optional polygon (map frame) bounding what is explored;
#                                         # RViz "Publish Point" clicks add vertices too
