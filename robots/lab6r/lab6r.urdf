<?xml version='1.0' encoding='ASCII'?>
<robot name="lab6r">
  <link name="base_link">
    <collision name="base_link_c">
      <geometry>
        <cylinder radius="0.09" length="0.1"/>
      </geometry>
      <origin xyz="0.0 0.0 0.05" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="link1">
    <collision name="link1_d">
      <geometry>
        <cylinder radius="0.06" length="0.33799999999999997"/>
      </geometry>
      <origin xyz="0.0 0.0 0.269" rpy="0.0 -0.0 0.0"/>
    </collision>
    <collision name="link1_a">
      <geometry>
        <cylinder radius="0.06" length="0.0365"/>
      </geometry>
      <origin xyz="0.01825 0.0 0.438" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="link2">
    <collision name="link2_a">
      <geometry>
        <cylinder radius="0.045" length="0.2515"/>
      </geometry>
      <origin xyz="0.12575 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="link3">
    <collision name="link3_a">
      <geometry>
        <cylinder radius="0.04" length="0.125"/>
      </geometry>
      <origin xyz="0.0625 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="link4">
    <collision name="link4_a">
      <geometry>
        <cylinder radius="0.035" length="0.092"/>
      </geometry>
      <origin xyz="0.046 0.0 0.0" rpy="-0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="link5"/>
  <link name="link6">
    <collision name="link6_d">
      <geometry>
        <cylinder radius="0.03" length="0.10279999999999999"/>
      </geometry>
      <origin xyz="0.0 0.0 0.10139999999999999" rpy="0.0 -0.0 0.0"/>
    </collision>
  </link>
  <link name="tool0"/>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="100.0" velocity="2.0" lower="-2.9670597283903604" upper="2.9670597283903604"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.0365 0.0 0.438" rpy="-1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="100.0" velocity="2.0" lower="-2.6179938779914944" upper="0.5235987755982988"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.2515 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="100.0" velocity="2.0" lower="-2.6179938779914944" upper="2.6179938779914944"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.125 0.0 0.0" rpy="0.0 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="100.0" velocity="2.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.092 0.0 0.0" rpy="1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="100.0" velocity="2.0" lower="-2.0943951023931953" upper="2.0943951023931953"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -0.0 0.0"/>
    <axis xyz="0.0 0.0 1.0"/>
    <limit effort="100.0" velocity="2.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0.0 0.0 0.1528" rpy="0.0 -0.0 0.0"/>
  </joint>
</robot>
