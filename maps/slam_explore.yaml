# Explorations of `scripts/bench slam` (issue #14): the office (the default world, from its usual
# start) and Willow Garage (a building-scale real map, from the corpus's first start), explored with
# a Kobuki's odometry error (config/sim_odom_kobuki.yaml) and scan matching. Same format as
# corpus/corpus.yaml (scripts/bench explore --index); file: relative to this folder.
seed: 1
robot_radius: 0.177
worlds:
  - name: office
    file: office.yaml
    kind: office
    fast: false
    description: "the default world: 2 m corridor, 12 furnished rooms with 1 m doors"
    time_limit_s: 1800
    starts:
      - [1.5, 8.0, 0.0]
  - name: willow_2010
    file: willow_2010.yaml
    kind: real
    fast: false
    description: "real gmapping map of Willow Garage (maps/README.md)"
    time_limit_s: 4400
    starts:
      - [31.85, 7.35, 1.03]
