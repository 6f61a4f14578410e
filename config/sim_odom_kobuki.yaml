# Odometry error of a Kobuki (TurtleBot 2), loaded over sim.yaml when a run asks for realistic
# odometry (scripted_mapping.launch odom_noise:=..., scripts/bench slam). sim.yaml itself keeps
# perfect odometry so that the existing tests stay as they are. Seeded by sim.yaml's `seed`.
# About 2 % of the distance travelled and 0.02 rad of heading per metre (wheel encoders with the
# Kobuki's factory-calibrated gyro), as systematic errors plus random noise of the same order.
odom_linear_scale_error: 0.02  # the wheels measure 2 % more distance than driven
odom_linear_noise: 0.01        # [m/sqrt(m)]
odom_yaw_drift: 0.02           # [rad/m] heading bias per metre travelled
odom_angular_noise: 0.01       # [rad/sqrt(rad)]
