# Waypoints [x, y] (world frame, m) through the box test world (free [0.2, 5.8] x [0.2, 3.8]).
waypoints:
  - [2.0, 2.0]
  - [4.5, 2.0]
  - [4.5, 3.2]
  - [1.5, 0.9]
