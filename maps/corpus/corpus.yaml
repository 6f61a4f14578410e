# Exploration corpus (scripts/make_corpus.py --seed 1): synthetic worlds of this folder and
# the real maps of maps/. file: relative to this folder. starts: [x, y, yaw] drawn in the main
# reachable component with clearance >= 0.277 m. time_limit_s: sim time to give a run.
# reachable_m2: free area under a 0.177 m disc robot's reachable poses. fast: the quick subset.
seed: 1
robot_radius: 0.177
worlds:
  - name: cave_small
    file: cave_small.yaml
    kind: cave
    fast: true
    description: "organic cave, curved walls one pixel thick"
    size_px: [262, 231]
    size_m: [8.38, 7.39]
    resolution: 0.032
    free_m2: 21.5
    reachable_m2: 21.5
    time_limit_s: 400
    starts:
      - [1.96, 1.864, 2.73]
      - [1.896, 1.704, -2.63]
      - [1.672, 5.128, -1.21]
  - name: open_edge_small
    file: open_edge_small.yaml
    kind: open_edge
    fast: true
    description: "rooms reaching the image edge, two stretches of outer wall left open"
    size_px: [180, 120]
    size_m: [9.0, 6.0]
    resolution: 0.05
    free_m2: 48.7
    reachable_m2: 48.3
    time_limit_s: 500
    starts:
      - [4.425, 3.875, 1.49]
      - [6.975, 0.625, -2.62]
      - [6.675, 2.775, -2.35]
  - name: edge_wall_small
    file: edge_wall_small.yaml
    kind: edge_wall
    fast: true
    description: "outer wall on the image's outermost pixel (one pixel, no margin)"
    size_px: [160, 120]
    size_m: [8.0, 6.0]
    resolution: 0.05
    free_m2: 42.9
    reachable_m2: 42.4
    time_limit_s: 500
    starts:
      - [6.875, 2.825, -1.92]
      - [0.525, 0.375, 0.51]
      - [5.975, 0.575, 2.49]
  - name: clutter_small
    file: clutter_small.yaml
    kind: clutter
    fast: true
    description: "clutter field: chair legs, 5-10 cm posts, leg-only tables"
    size_px: [344, 264]
    size_m: [8.6, 6.6]
    resolution: 0.025
    free_m2: 45.1
    reachable_m2: 45.0
    time_limit_s: 500
    starts:
      - [1.438, 5.462, -2.82]
      - [1.288, 1.538, 2.37]
      - [0.463, 1.838, 3.01]
  - name: doors_small
    file: doors_small.yaml
    kind: doors
    fast: true
    description: "rooms joined by 0.5-0.7 m doors (robot 0.354 m wide)"
    size_px: [172, 152]
    size_m: [8.6, 7.6]
    resolution: 0.05
    free_m2: 51.5
    reachable_m2: 51.4
    time_limit_s: 600
    starts:
      - [2.625, 3.625, -1.44]
      - [2.425, 1.425, 1.56]
      - [3.325, 3.025, -2.98]
  - name: coarse_small
    file: coarse_small.yaml
    kind: coarse
    fast: true
    description: "rooms at 0.1 m per pixel, walls one pixel thick"
    size_px: [106, 76]
    size_m: [10.6, 7.6]
    resolution: 0.1
    free_m2: 64.1
    reachable_m2: 63.9
    time_limit_s: 600
    starts:
      - [5.45, 5.65, 3.11]
      - [5.35, 5.05, -0.03]
      - [5.65, 1.35, -1.14]
  - name: cave_a
    file: cave_a.yaml
    kind: cave
    fast: false
    description: "organic cave, curved walls one pixel thick"
    size_px: [512, 512]
    size_m: [16.38, 16.38]
    resolution: 0.032
    free_m2: 111.2
    reachable_m2: 111.1
    time_limit_s: 800
    starts:
      - [5.384, 4.136, 1.34]
      - [5.352, 1.672, -2.99]
      - [5.192, 5.8, -0.22]
  - name: cave_b
    file: cave_b.yaml
    kind: cave
    fast: false
    description: "organic cave, curved walls one pixel thick"
    size_px: [450, 388]
    size_m: [14.4, 12.42]
    resolution: 0.032
    free_m2: 72.4
    reachable_m2: 72.4
    time_limit_s: 600
    starts:
      - [11.88, 1.128, -0.84]
      - [5.16, 7.688, -2.11]
      - [1.8, 7.848, -1.77]
  - name: open_edge_a
    file: open_edge_a.yaml
    kind: open_edge
    fast: false
    description: "rooms reaching the image edge, three stretches of outer wall left open"
    size_px: [360, 240]
    size_m: [18.0, 12.0]
    resolution: 0.05
    free_m2: 197.6
    reachable_m2: 196.3
    time_limit_s: 1100
    starts:
      - [5.175, 2.475, 0.01]
      - [0.875, 2.175, -1.66]
      - [4.825, 2.775, -0.83]
  - name: edge_wall_a
    file: edge_wall_a.yaml
    kind: edge_wall
    fast: false
    description: "outer wall on the image's two outermost pixels, no margin"
    size_px: [320, 240]
    size_m: [16.0, 12.0]
    resolution: 0.05
    free_m2: 173.4
    reachable_m2: 172.1
    time_limit_s: 1000
    starts:
      - [0.425, 0.725, -1.04]
      - [2.825, 1.275, -0.21]
      - [3.075, 10.375, 2.89]
  - name: fine_rooms
    file: fine_rooms.yaml
    kind: fine
    fast: false
    description: "rooms at 0.02 m per pixel"
    size_px: [730, 530]
    size_m: [14.6, 10.6]
    resolution: 0.02
    free_m2: 130.1
    reachable_m2: 129.8
    time_limit_s: 900
    starts:
      - [13.59, 0.37, 1.2]
      - [6.07, 0.93, -2.32]
      - [8.91, 8.83, -1.65]
  - name: fine_cave
    file: fine_cave.yaml
    kind: fine
    fast: false
    description: "organic cave, curved walls one pixel thick"
    size_px: [416, 416]
    size_m: [10.4, 10.4]
    resolution: 0.025
    free_m2: 39.0
    reachable_m2: 38.9
    time_limit_s: 500
    starts:
      - [6.138, 8.088, -0.73]
      - [4.412, 3.412, -0.97]
      - [4.238, 2.812, -1.58]
  - name: coarse_rooms
    file: coarse_rooms.yaml
    kind: coarse
    fast: false
    description: "rooms at 0.1 m per pixel, walls one pixel thick"
    size_px: [226, 156]
    size_m: [22.6, 15.6]
    resolution: 0.1
    free_m2: 304.0
    reachable_m2: 303.2
    time_limit_s: 1600
    starts:
      - [13.85, 5.05, -0.81]
      - [16.85, 12.45, -1.56]
      - [2.65, 6.85, 1.63]
  - name: doors_a
    file: doors_a.yaml
    kind: doors
    fast: false
    description: "rooms joined by 0.5-0.7 m doors (robot 0.354 m wide)"
    size_px: [332, 252]
    size_m: [16.6, 12.6]
    resolution: 0.05
    free_m2: 176.3
    reachable_m2: 174.9
    time_limit_s: 1000
    starts:
      - [13.625, 7.175, -1.73]
      - [1.225, 4.575, -0.85]
      - [4.625, 3.025, 1.01]
  - name: clutter_a
    file: clutter_a.yaml
    kind: clutter
    fast: false
    description: "clutter field: chair legs, 5-10 cm posts, leg-only tables"
    size_px: [624, 464]
    size_m: [15.6, 11.6]
    resolution: 0.025
    free_m2: 159.2
    reachable_m2: 159.1
    time_limit_s: 1000
    starts:
      - [9.412, 3.713, -2.24]
      - [14.312, 8.588, -2.89]
      - [1.488, 1.362, -0.83]
  - name: corridor_a
    file: corridor_a.yaml
    kind: corridor
    fast: false
    description: "long winding corridor (1.79 m wide) with 4 small rooms off it"
    size_px: [532, 292]
    size_m: [26.6, 14.6]
    resolution: 0.05
    free_m2: 155.3
    reachable_m2: 155.1
    time_limit_s: 1000
    starts:
      - [24.825, 2.225, -0.61]
      - [7.575, 8.775, -0.76]
      - [11.975, 8.775, 2.53]
  - name: corridor_b
    file: corridor_b.yaml
    kind: corridor
    fast: false
    description: "offices: 1.4 m corridor, 20 rooms with 0.7-0.9 m doors"
    size_px: [892, 180]
    size_m: [44.6, 9.0]
    resolution: 0.05
    free_m2: 344.6
    reachable_m2: 344.0
    time_limit_s: 1700
    starts:
      - [43.475, 5.425, -1.5]
      - [1.125, 7.775, 0.05]
      - [15.875, 6.375, 2.69]
  - name: thin_walls
    file: thin_walls.yaml
    kind: thin_walls
    fast: false
    description: "walls one 0.03 m pixel thick, diagonal partitions"
    size_px: [487, 420]
    size_m: [14.61, 12.6]
    resolution: 0.03
    free_m2: 160.8
    reachable_m2: 160.2
    time_limit_s: 1000
    starts:
      - [8.115, 11.355, 0.83]
      - [1.065, 1.905, -2.9]
      - [7.845, 10.635, -0.15]
  - name: hall_a
    file: hall_a.yaml
    kind: hall
    fast: false
    description: "open hall 28 x 14 m (wider than the 12 m lidar range), pillars, tables"
    size_px: [572, 292]
    size_m: [28.6, 14.6]
    resolution: 0.05
    free_m2: 367.4
    reachable_m2: 367.3
    time_limit_s: 1800
    starts:
      - [18.425, 4.925, -1.53]
      - [19.275, 4.175, 1.39]
      - [1.525, 1.225, -1.79]
  - name: hall_b
    file: hall_b.yaml
    kind: hall
    fast: false
    description: "open hall 20 x 19 m (wider than the 12 m lidar range), pillars, tables"
    size_px: [412, 392]
    size_m: [20.6, 19.6]
    resolution: 0.05
    free_m2: 360.3
    reachable_m2: 360.1
    time_limit_s: 1800
    starts:
      - [2.875, 4.625, -2.06]
      - [1.975, 17.425, -1.06]
      - [18.075, 11.775, -2.21]
  - name: office_16a
    file: office_16a.yaml
    kind: office
    fast: false
    description: "offices: 2.0 m corridor, 16 rooms with 0.8-1.0 m doors"
    size_px: [412, 412]
    size_m: [20.6, 20.6]
    resolution: 0.05
    free_m2: 365.4
    reachable_m2: 362.8
    time_limit_s: 1800
    starts:
      - [12.925, 6.725, 0.26]
      - [6.475, 7.875, -2.57]
      - [3.925, 7.975, -1.46]
  - name: office_16b
    file: office_16b.yaml
    kind: office
    fast: false
    description: "offices: 1.8 m corridor, 16 rooms with 0.8-0.9 m doors"
    size_px: [412, 398]
    size_m: [20.6, 19.9]
    resolution: 0.05
    free_m2: 351.2
    reachable_m2: 348.7
    time_limit_s: 1700
    starts:
      - [10.175, 10.625, 0.99]
      - [6.325, 6.975, -1.23]
      - [5.125, 2.675, 0.53]
  - name: large_a
    file: large_a.yaml
    kind: large
    fast: false
    description: "large floor: rooms by partition, 2 m corridors across blocks over 14 m"
    size_px: [812, 812]
    size_m: [40.6, 40.6]
    resolution: 0.05
    free_m2: 1497.1
    reachable_m2: 1492.8
    time_limit_s: 6300
    starts:
      - [1.875, 7.025, 0.02]
      - [16.125, 7.275, 0.68]
      - [30.175, 29.375, 2.24]
  - name: large_b
    file: large_b.yaml
    kind: large
    fast: false
    description: "large floor at 0.1 m: rooms and corridors, walls one pixel thick"
    size_px: [506, 306]
    size_m: [50.6, 30.6]
    resolution: 0.1
    free_m2: 1413.3
    reachable_m2: 1411.6
    time_limit_s: 6000
    starts:
      - [2.95, 26.95, 0.37]
      - [11.25, 16.65, 2.18]
      - [7.85, 8.25, -2.77]
  - name: yujin_inno_room
    file: ../yujin_inno_room.yaml
    kind: real
    fast: false
    description: "real map of maps/ (maps/README.md)"
    size_px: [184, 193]
    size_m: [9.2, 9.65]
    resolution: 0.05
    free_m2: 41.4
    reachable_m2: 40.5
    time_limit_s: 500
    starts:
      - [5.375, 2.175, -2.48]
      - [4.025, 4.275, -2.68]
      - [7.975, 4.875, 1.53]
  - name: yujin_rnd_hokuyo
    file: ../yujin_rnd_hokuyo.yaml
    kind: real
    fast: false
    description: "real map of maps/ (maps/README.md)"
    size_px: [732, 389]
    size_m: [36.6, 19.45]
    resolution: 0.05
    free_m2: 152.4
    reachable_m2: 128.9
    time_limit_s: 900
    starts:
      - [24.725, 10.875, 0.96]
      - [2.625, 2.125, -1.44]
      - [17.225, 12.125, -0.82]
  - name: mit_building_31
    file: ../mit_building_31.yaml
    kind: real
    fast: false
    description: "real map of maps/ (maps/README.md)"
    size_px: [693, 648]
    size_m: [34.65, 32.4]
    resolution: 0.05
    free_m2: 1077.7
    reachable_m2: 1058.3
    time_limit_s: 4600
    starts:
      - [1.025, -5.425, 2.18]
      - [5.625, 7.325, -0.67]
      - [-13.275, 11.875, -0.68]
  - name: willow_2010
    file: ../willow_2010.yaml
    kind: real
    fast: false
    description: "real map of maps/ (maps/README.md)"
    size_px: [566, 608]
    size_m: [56.6, 60.8]
    resolution: 0.1
    free_m2: 1092.1
    reachable_m2: 1013.7
    time_limit_s: 4400
    starts:
      - [31.85, 7.35, 1.03]
      - [34.65, 22.95, -0.17]
      - [31.65, 25.75, -0.19]
