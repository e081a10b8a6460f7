<?xml version="1.0"?>
<!--
  Nextage-like dual-arm robot, written by the demoplan project.
  Kinematics (joint names, origins, axes, position/velocity/effort limits) are the
  published facts of Kawada's Nextage OPEN as given in rtmros_nextage's NextageOpen.urdf
  (BSD); the velocity limits of 0.5 rad/s are that file's, far below the hardware's.
  Collision geometry is the project's own coarse boxes, cylinders and spheres, sized from
  the joint offsets; nothing here comes from the Kawada 3D model.
  Chains: WAIST -> RARM_JOINT5_Link (or LARM_JOINT5_Link) includes the waist yaw
  CHEST_JOINT0, as in the paper (7 joints).
-->
<robot name="nextage_like">
  <link name="WAIST">
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.14" length="0.2"/></geometry>
    </collision>
  </link>
  <link name="CHEST_JOINT0_Link">
    <collision>
      <origin xyz="-0.02 0 0.22" rpy="0 0 0"/>
      <geometry><box size="0.22 0.2 0.4"/></geometry>
    </collision>
  </link>
  <link name="HEAD_JOINT0_Link">
    <collision>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="HEAD_JOINT1_Link">
    <collision>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry><box size="0.14 0.2 0.14"/></geometry>
    </collision>
  </link>

  <link name="LARM_JOINT0_Link">
    <collision>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT1_Link">
    <collision>
      <origin xyz="0 0.095 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.25"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT2_Link">
    <collision>
      <origin xyz="-0.015 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT3_Link">
    <collision>
      <origin xyz="0 0 -0.1175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.235"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT4_Link">
    <collision>
      <origin xyz="-0.02 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.07 0.1"/></geometry>
    </collision>
  </link>
  <link name="LARM_JOINT5_Link">
    <collision>
      <origin xyz="-0.03 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>

  <link name="RARM_JOINT0_Link">
    <collision>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT1_Link">
    <collision>
      <origin xyz="0 -0.095 -0.125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.25"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT2_Link">
    <collision>
      <origin xyz="-0.015 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT3_Link">
    <collision>
      <origin xyz="0 0 -0.1175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.235"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT4_Link">
    <collision>
      <origin xyz="-0.02 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.07 0.1"/></geometry>
    </collision>
  </link>
  <link name="RARM_JOINT5_Link">
    <collision>
      <origin xyz="-0.03 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.06"/></geometry>
    </collision>
  </link>

  <joint name="CHEST_JOINT0" type="revolute">
    <parent link="WAIST"/>
    <child link="CHEST_JOINT0_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.84489" upper="2.84489" effort="100" velocity="0.5"/>
  </joint>
  <joint name="HEAD_JOINT0" type="revolute">
    <parent link="CHEST_JOINT0_Link"/>
    <child link="HEAD_JOINT0_Link"/>
    <origin xyz="0 0 0.5695" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.22173" upper="1.22173" effort="100" velocity="0.5"/>
  </joint>
  <joint name="HEAD_JOINT1" type="revolute">
    <parent link="HEAD_JOINT0_Link"/>
    <child link="HEAD_JOINT1_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="1.22173" effort="100" velocity="0.5"/>
  </joint>

  <joint name="LARM_JOINT0" type="revolute">
    <parent link="CHEST_JOINT0_Link"/>
    <child link="LARM_JOINT0_Link"/>
    <origin xyz="0 0.145 0.370296" rpy="-0.261799 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53589" upper="1.53589" effort="150" velocity="0.5"/>
  </joint>
  <joint name="LARM_JOINT1" type="revolute">
    <parent link="LARM_JOINT0_Link"/>
    <child link="LARM_JOINT1_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.44346" upper="1.0472" effort="200" velocity="0.5"/>
  </joint>
  <joint name="LARM_JOINT2" type="revolute">
    <parent link="LARM_JOINT1_Link"/>
    <child link="LARM_JOINT2_Link"/>
    <origin xyz="0 0.095 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.75762" upper="0" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LARM_JOINT3" type="revolute">
    <parent link="LARM_JOINT2_Link"/>
    <child link="LARM_JOINT3_Link"/>
    <origin xyz="-0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.8326" upper="2.87979" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LARM_JOINT4" type="revolute">
    <parent link="LARM_JOINT3_Link"/>
    <child link="LARM_JOINT4_Link"/>
    <origin xyz="0 0 -0.235" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.74533" upper="1.74533" effort="100" velocity="0.5"/>
  </joint>
  <joint name="LARM_JOINT5" type="revolute">
    <parent link="LARM_JOINT4_Link"/>
    <child link="LARM_JOINT5_Link"/>
    <origin xyz="-0.047 0 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.84489" upper="2.84489" effort="100" velocity="0.5"/>
  </joint>

  <joint name="RARM_JOINT0" type="revolute">
    <parent link="CHEST_JOINT0_Link"/>
    <child link="RARM_JOINT0_Link"/>
    <origin xyz="0 -0.145 0.370296" rpy="0.261799 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53589" upper="1.53589" effort="150" velocity="0.5"/>
  </joint>
  <joint name="RARM_JOINT1" type="revolute">
    <parent link="RARM_JOINT0_Link"/>
    <child link="RARM_JOINT1_Link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.44346" upper="1.0472" effort="200" velocity="0.5"/>
  </joint>
  <joint name="RARM_JOINT2" type="revolute">
    <parent link="RARM_JOINT1_Link"/>
    <child link="RARM_JOINT2_Link"/>
    <origin xyz="0 -0.095 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.75762" upper="0" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RARM_JOINT3" type="revolute">
    <parent link="RARM_JOINT2_Link"/>
    <child link="RARM_JOINT3_Link"/>
    <origin xyz="-0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.87979" upper="1.8326" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RARM_JOINT4" type="revolute">
    <parent link="RARM_JOINT3_Link"/>
    <child link="RARM_JOINT4_Link"/>
    <origin xyz="0 0 -0.235" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.74533" upper="1.74533" effort="100" velocity="0.5"/>
  </joint>
  <joint name="RARM_JOINT5" type="revolute">
    <parent link="RARM_JOINT4_Link"/>
    <child link="RARM_JOINT5_Link"/>
    <origin xyz="-0.047 0 -0.09" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.84489" upper="2.84489" effort="100" velocity="0.5"/>
  </joint>
</robot>
