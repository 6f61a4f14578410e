<?xml version="1.0"?>
<!-- Kobuki TurtleBot 2 with a 2D lidar on its top plate, as plain URDF (xacro is not in Debian).
     Dimensions from the Kobuki and TurtleBot 2 hardware descriptions; frames follow REP-105/120:
     base_footprint on the floor, base_link at the wheel-axle plane, laser above base_link.
     Every joint is fixed (the wheels are drawn, not driven), so robot_state_publisher publishes
     the whole tree on /tf_static without any joint_states. -->
<robot name="turtlebot2">
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <material name="plate"><color rgba="0.85 0.85 0.85 0.9"/></material>
  <material name="lidar"><color rgba="0.1 0.3 0.8 1"/></material>

  <link name="base_footprint"/>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0102" rpy="0 0 0"/>
  </joint>

  <!-- Kobuki base: 0.354 m diameter, about 0.09 m tall -->
  <link name="base_link">
    <visual>
      <origin xyz="0.001 0 0.05199" rpy="0 0 0"/>
      <geometry><cylinder length="0.10938" radius="0.177"/></geometry>
      <material name="dark"/>
    </visual>
    <visual>
      <!-- a bumper mark at the front, so the heading is visible in RViz -->
      <origin xyz="0.15 0 0.105" rpy="0 0 0"/>
      <geometry><box size="0.04 0.12 0.01"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.0 0 0.05949" rpy="0 0 0"/>
      <geometry><cylinder length="0.10938" radius="0.178"/></geometry>
    </collision>
    <inertial>
      <mass value="2.4"/>
      <origin xyz="0.01 0 0"/>
      <inertia ixx="0.019995" ixy="0" ixz="0" iyy="0.019995" iyz="0" izz="0.03675"/>
    </inertial>
  </link>

  <joint name="wheel_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0.00 0.115 0.0250" rpy="-1.5708 0 0"/>
  </joint>
  <link name="wheel_left_link">
    <visual>
      <geometry><cylinder length="0.0206" radius="0.0352"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="wheel_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0.00 -0.115 0.0250" rpy="-1.5708 0 0"/>
  </joint>
  <link name="wheel_right_link">
    <visual>
      <geometry><cylinder length="0.0206" radius="0.0352"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <!-- TurtleBot 2 stack: three plates on standoffs -->
  <joint name="plate_bottom_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_bottom_link"/>
    <origin xyz="-0.04334 0 0.13" rpy="0 0 0"/>
  </joint>
  <link name="plate_bottom_link">
    <visual>
      <geometry><cylinder length="0.006" radius="0.165"/></geometry>
      <material name="plate"/>
    </visual>
  </link>
  <joint name="plate_middle_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_middle_link"/>
    <origin xyz="-0.01364 0 0.18" rpy="0 0 0"/>
  </joint>
  <link name="plate_middle_link">
    <visual>
      <geometry><cylinder length="0.006" radius="0.165"/></geometry>
      <material name="plate"/>
    </visual>
  </link>
  <joint name="plate_top_joint" type="fixed">
    <parent link="base_link"/>
    <child link="plate_top_link"/>
    <origin xyz="-0.01364 0 0.38" rpy="0 0 0"/>
  </joint>
  <link name="plate_top_link">
    <visual>
      <geometry><cylinder length="0.006" radius="0.165"/></geometry>
      <material name="plate"/>
    </visual>
  </link>
  <joint name="standoffs_joint" type="fixed">
    <parent link="base_link"/>
    <child link="standoffs_link"/>
    <origin xyz="-0.01364 0 0.255" rpy="0 0 0"/>
  </joint>
  <link name="standoffs_link">
    <visual>
      <origin xyz="0.12 0.09 0"/>
      <geometry><cylinder length="0.25" radius="0.006"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.12 -0.09 0"/>
      <geometry><cylinder length="0.25" radius="0.006"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.1 0.12 0"/>
      <geometry><cylinder length="0.25" radius="0.006"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="-0.1 -0.12 0"/>
      <geometry><cylinder length="0.25" radius="0.006"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <!-- 2D lidar (RPLidar A2 class) on the middle plate, 0.30 m above base_link: the same pose as
       config/sim.yaml (laser_x/y/z/yaw) gives the simulated one -->
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser"/>
    <origin xyz="0.0 0 0.30" rpy="0 0 0"/>
  </joint>
  <link name="laser">
    <visual>
      <origin xyz="0 0 -0.02"/>
      <geometry><cylinder length="0.04" radius="0.038"/></geometry>
      <material name="lidar"/>
    </visual>
  </link>
</robot>
