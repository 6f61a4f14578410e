# Waypoints [x, y] (world frame, m): a short drive into the apartment world (the first legs of
# maps/apartment_route.yaml) that leaves doors and rooms unseen, so a map made from it has frontiers.
waypoints:
  - [1.00, 3.00]
  - [5.00, 3.00]
  - [8.50, 3.50]
