# Published by the simulator each time the robot touches an obstacle (like Kobuki's bumper event).
Header header
uint32 total_contacts               # contacts since start or the last reset
geometry_msgs/Pose2D pose           # ground-truth pose at contact, world frame
