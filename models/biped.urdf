<?xml version="1.0"?>
<!--
  Sagittal-plane biped of Ishiguro, Fujii and Eggenberger Hotz (2003), rebuilt for
  nmcpg_drake (see SPEC.md section 1). Eight uniform-density boxes, seven actuated revolute
  joints about the lateral axis.

  Conventions (documented in nmcpg_drake/biped.py too):
  * x forward, y left, z up. Every joint's axis is chosen so that a POSITIVE joint angle and a
    POSITIVE torque mean EXTENSION: torso leaning back, thigh swinging back, knee
    straightening, ankle plantar-flexing (toes down). All joints are 0 when standing straight.
  * Sizes and masses are the study's table, except the feet: the study lists 0.10 deep x
    0.36 wide, but two 0.36-wide feet side by side would overlap (the hips are 0.18 apart),
    so each foot here is 0.16 wide (both together span 0.34 m, inside the 0.36-m waist) and
    keeps the study's 0.10-m depth (fore-aft length). Foot thickness 0.04 m, sole 0.05 m below
    the ankle axis, ankle 0.03 m behind the foot's centre.
  * Contact: four spheres (radius 0.01 m) at the sole's corners of each foot.
  * Upright waist-centre height above the sole: 0.05 + 0.44 + 0.47 + 0.05 = 1.01 m.
  * The waist is not joined to the world here: the code adds a planar joint (default) or
    leaves it floating (6 DoF).
-->
<robot name="nmcpg_biped">
  <material name="torso_blue"><color rgba="0.2 0.35 0.7 1"/></material>
  <material name="waist_grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <material name="left_green"><color rgba="0.2 0.6 0.3 1"/></material>
  <material name="right_orange"><color rgba="0.85 0.45 0.1 1"/></material>
  <link name="waist">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.011633333" ixy="0" ixz="0" iyy="0.0016666667" iyz="0" izz="0.011633333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><box size="0.1 0.36 0.1"/></geometry>
      <material name="waist_grey"/>
    </visual>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.28"/>
      <mass value="2"/>
      <inertia ixx="0.067266667" ixy="0" ixz="0" iyy="0.053933333" iyz="0" izz="0.016666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.28"/>
      <geometry><box size="0.1 0.3 0.56"/></geometry>
      <material name="torso_blue"/>
    </visual>
  </link>
  <joint name="torso_joint" type="revolute">
    <parent link="waist"/>
    <child link="torso"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="torso_joint_trans">
    <actuator name="torso_joint_motor"/>
    <joint name="torso_joint"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
  <link name="left_thigh">
    <inertial>
      <origin xyz="0 0 -0.22"/>
      <mass value="1"/>
      <inertia ixx="0.016433333" ixy="0" ixz="0" iyy="0.016433333" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22"/>
      <geometry><box size="0.06 0.06 0.44"/></geometry>
      <material name="left_green"/>
    </visual>
  </link>
  <link name="left_shank">
    <inertial>
      <origin xyz="0 0 -0.235"/>
      <mass value="1"/>
      <inertia ixx="0.018616667" ixy="0" ixz="0" iyy="0.018616667" iyz="0" izz="0.00041666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.235"/>
      <geometry><box size="0.05 0.05 0.47"/></geometry>
      <material name="left_green"/>
    </visual>
  </link>
  <link name="left_foot">
    <inertial>
      <origin xyz="0.02 0 -0.03"/>
      <mass value="1"/>
      <inertia ixx="0.0022666667" ixy="0" ixz="0" iyy="0.00096666667" iyz="0" izz="0.0029666667"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.03"/>
      <geometry><box size="0.1 0.16 0.04"/></geometry>
      <material name="left_green"/>
    </visual>
    <collision name="sole_0">
      <origin xyz="-0.03 0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="sole_1">
      <origin xyz="-0.03 -0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="sole_2">
      <origin xyz="0.07 0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="sole_3">
      <origin xyz="0.07 -0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <link name="right_thigh">
    <inertial>
      <origin xyz="0 0 -0.22"/>
      <mass value="1"/>
      <inertia ixx="0.016433333" ixy="0" ixz="0" iyy="0.016433333" iyz="0" izz="0.0006"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.22"/>
      <geometry><box size="0.06 0.06 0.44"/></geometry>
      <material name="right_orange"/>
    </visual>
  </link>
  <link name="right_shank">
    <inertial>
      <origin xyz="0 0 -0.235"/>
      <mass value="1"/>
      <inertia ixx="0.018616667" ixy="0" ixz="0" iyy="0.018616667" iyz="0" izz="0.00041666667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.235"/>
      <geometry><box size="0.05 0.05 0.47"/></geometry>
      <material name="right_orange"/>
    </visual>
  </link>
  <link name="right_foot">
    <inertial>
      <origin xyz="0.02 0 -0.03"/>
      <mass value="1"/>
      <inertia ixx="0.0022666667" ixy="0" ixz="0" iyy="0.00096666667" iyz="0" izz="0.0029666667"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.03"/>
      <geometry><box size="0.1 0.16 0.04"/></geometry>
      <material name="right_orange"/>
    </visual>
    <collision name="sole_0">
      <origin xyz="-0.03 0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="sole_1">
      <origin xyz="-0.03 -0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="sole_2">
      <origin xyz="0.07 0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision name="sole_3">
      <origin xyz="0.07 -0.07 -0.04"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="left_hip" type="revolute">
    <parent link="waist"/>
    <child link="left_thigh"/>
    <origin xyz="0 0.09 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.7" effort="40" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="left_hip_trans">
    <actuator name="left_hip_motor"/>
    <joint name="left_hip"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
  <joint name="right_hip" type="revolute">
    <parent link="waist"/>
    <child link="right_thigh"/>
    <origin xyz="0 -0.09 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.7" effort="40" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="right_hip_trans">
    <actuator name="right_hip_motor"/>
    <joint name="right_hip"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
  <joint name="left_knee" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shank"/>
    <origin xyz="0 0 -0.44"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.2" upper="0" effort="40" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="left_knee_trans">
    <actuator name="left_knee_motor"/>
    <joint name="left_knee"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
  <joint name="right_knee" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shank"/>
    <origin xyz="0 0 -0.44"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.2" upper="0" effort="40" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="right_knee_trans">
    <actuator name="right_knee_motor"/>
    <joint name="right_knee"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
  <joint name="left_ankle" type="revolute">
    <parent link="left_shank"/>
    <child link="left_foot"/>
    <origin xyz="0 0 -0.47"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7" upper="0.7" effort="20" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="left_ankle_trans">
    <actuator name="left_ankle_motor"/>
    <joint name="left_ankle"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
  <joint name="right_ankle" type="revolute">
    <parent link="right_shank"/>
    <child link="right_foot"/>
    <origin xyz="0 0 -0.47"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7" upper="0.7" effort="20" velocity="20"/>
    <dynamics damping="0.5"/>
  </joint>
  <transmission type="SimpleTransmission" name="right_ankle_trans">
    <actuator name="right_ankle_motor"/>
    <joint name="right_ankle"/>
    <mechanicalReduction>1</mechanicalReduction>
  </transmission>
</robot>
