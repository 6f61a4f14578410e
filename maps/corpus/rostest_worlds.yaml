# The office of the whole-system rostest (src/explorer_bringup/test/explore_office.test) as a
# bench index, from the test's start: `scripts/bench explore --index maps/corpus/rostest_worlds.yaml
# --seeds 3 --speed 8` runs it three times (one start, listed three times: seed k takes start k).
# Same format as corpus.yaml; file: relative to this folder.
seed: 1
robot_radius: 0.177
worlds:
  - name: office
    file: ../office.yaml
    kind: office
    fast: false
    description: "the rostest office: 12 furnished rooms off a 2 m corridor, desks against the outer wall"
    time_limit_s: 1500
    starts:
      - [1.5, 8.0, 0.0]
      - [1.5, 8.0, 0.0]
      - [1.5, 8.0, 0.0]
