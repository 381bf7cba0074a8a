<mujoco model="gaitforge">
  <compiler angle="radian"/>

  <option timestep="0.01" integrator="implicitfast" iterations="50" ls_iterations="20">
    <flag midphase="disable" island="disable"/>
  </option>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" mark="edge" rgb1="0.3 0.34 0.38" rgb2="0.22 0.25 0.28" markrgb="0.6 0.6 0.6" width="512" height="512"/>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.95 0.97 1" width="256" height="1536"/>
    <material name="grid" texture="grid" texuniform="true" reflectance="0.05"/>
  </asset>

  <worldbody>
    <geom name="floor" size="75 75 0.1" type="plane" material="grid"/>
    <geom name="wall0" size="75 1 0.1" pos="75 0 1" quat="0.707107 0 -0.707107 0" type="plane" rgba="0.5 0.55 0.6 0.25"/>
    <geom name="wall1" size="75 1 0.1" pos="-75 0 1" quat="0.707107 0 0.707107 0" type="plane" rgba="0.5 0.55 0.6 0.25"/>
    <geom name="wall2" size="75 1 0.1" pos="0 75 1" quat="0.707107 0.707107 0 0" type="plane" rgba="0.5 0.55 0.6 0.25"/>
    <geom name="wall3" size="75 1 0.1" pos="0 -75 1" quat="0.707107 -0.707107 0 0" type="plane" rgba="0.5 0.55 0.6 0.25"/>
    <light name="sun" pos="0 0 10" dir="-0.282216 0.188144 -0.940721" diffuse="0.8 0.8 0.8" specular="0.1 0.1 0.1" type="directional"/>
    <body name="goal" pos="10 0 0" mocap="true">
      <geom name="goal_disc" size="6 0.005" pos="0 0 0.005" type="cylinder" contype="0" conaffinity="0" rgba="0.2 0.8 0.3 0.25"/>
      <geom name="goal_pole" size="0.08 1" pos="0 0 1" type="cylinder" contype="0" conaffinity="0" rgba="0.95 0.75 0.1 1"/>
    </body>
    <body name="torso" pos="0 0 0.901262">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.129457 0.154815" quat="0 1 0 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="head" pos="0 0 0.334272">
        <joint name="head_jx" stiffness="314.159" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="head_jy" stiffness="314.159" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="head_jz" stiffness="314.159" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="head_geom" size="0.05 0.0406394" pos="0 0 0.0406394" quat="0 1 0 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
        <site name="head_site" pos="0 0 0.0406394"/>
      </body>
      <body name="left_upper_leg" pos="0 0.13 -0.284272">
        <joint name="left_upper_leg_jx" stiffness="178.073" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="left_upper_leg_jy" stiffness="178.073" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="left_upper_leg_jz" stiffness="178.073" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="left_upper_leg_geom" size="0.0376438 0.148495" pos="0 0 -0.148495" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="left_upper_leg_site" pos="0 0 -0.148495"/>
        <body name="left_lower_leg" pos="0 0 -0.29699">
          <joint name="left_lower_leg_jx" stiffness="452.389" range="-0.174533 0.174533" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="left_lower_leg_jy" stiffness="452.389" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="left_lower_leg_jz" stiffness="452.389" range="-0.174533 0.174533" armature="0.1" damping="1" limited="true"/>
          <geom name="left_lower_leg_geom" size="0.06 0.1" pos="0 0 -0.1" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="left_lower_leg_site" pos="0 0 -0.1"/>
          <body name="left_foot" pos="0 0 -0.2">
            <joint name="left_foot_jx" stiffness="1809.56" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
            <joint name="left_foot_jy" stiffness="1809.56" range="-0.698132 0.698132" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
            <joint name="left_foot_jz" stiffness="1809.56" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
            <geom name="left_foot_geom" size="0.12 0.24" pos="0.12 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.2 0.3 0.5 1"/>
            <site name="left_foot_site" pos="0.12 0 0"/>
          </body>
        </body>
      </body>
      <body name="right_upper_leg" pos="0 -0.13 -0.284272">
        <joint name="right_upper_leg_jx" stiffness="178.073" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="right_upper_leg_jy" stiffness="178.073" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="right_upper_leg_jz" stiffness="178.073" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="right_upper_leg_geom" size="0.0376438 0.148495" pos="0 0 -0.148495" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="right_upper_leg_site" pos="0 0 -0.148495"/>
        <body name="right_lower_leg" pos="0 0 -0.29699">
          <joint name="right_lower_leg_jx" stiffness="452.389" range="-0.174533 0.174533" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="right_lower_leg_jy" stiffness="452.389" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="right_lower_leg_jz" stiffness="452.389" range="-0.174533 0.174533" armature="0.1" damping="1" limited="true"/>
          <geom name="right_lower_leg_geom" size="0.06 0.1" pos="0 0 -0.1" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="right_lower_leg_site" pos="0 0 -0.1"/>
          <body name="right_foot" pos="0 0 -0.2">
            <joint name="right_foot_jx" stiffness="1809.56" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
            <joint name="right_foot_jy" stiffness="1809.56" range="-0.698132 0.698132" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
            <joint name="right_foot_jz" stiffness="1809.56" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
            <geom name="right_foot_geom" size="0.12 0.24" pos="0.12 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.2 0.3 0.5 1"/>
            <site name="right_foot_site" pos="0.12 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.2699 39.2699" biastype="affine" gainprm="109.662" biasprm="0 -314.159 -3.14159"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.2699 39.2699" biastype="affine" gainprm="164.493" biasprm="0 -314.159 -3.14159"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.2699 39.2699" biastype="affine" gainprm="164.493" biasprm="0 -314.159 -3.14159"/>
    <general name="left_upper_leg_jx_act" joint="left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-22.2591 22.2591" biastype="affine" gainprm="93.2387" biasprm="0 -178.073 -1.78073"/>
    <general name="left_upper_leg_jy_act" joint="left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-22.2591 22.2591" biastype="affine" gainprm="186.477" biasprm="0 -178.073 -1.78073"/>
    <general name="left_upper_leg_jz_act" joint="left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-22.2591 22.2591" biastype="affine" gainprm="93.2387" biasprm="0 -178.073 -1.78073"/>
    <general name="left_lower_leg_jx_act" joint="left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-56.5487 56.5487" biastype="affine" gainprm="78.9568" biasprm="0 -452.389 -4.52389"/>
    <general name="left_lower_leg_jy_act" joint="left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-56.5487 56.5487" biastype="affine" gainprm="592.176" biasprm="0 -452.389 -4.52389"/>
    <general name="left_lower_leg_jz_act" joint="left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-56.5487 56.5487" biastype="affine" gainprm="78.9568" biasprm="0 -452.389 -4.52389"/>
    <general name="left_foot_jx_act" joint="left_foot_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-226.195 226.195" biastype="affine" gainprm="631.655" biasprm="0 -1809.56 -18.0956"/>
    <general name="left_foot_jy_act" joint="left_foot_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-226.195 226.195" biastype="affine" gainprm="1263.31" biasprm="0 -1809.56 -18.0956"/>
    <general name="left_foot_jz_act" joint="left_foot_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-226.195 226.195" biastype="affine" gainprm="473.741" biasprm="0 -1809.56 -18.0956"/>
    <general name="right_upper_leg_jx_act" joint="right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-22.2591 22.2591" biastype="affine" gainprm="93.2387" biasprm="0 -178.073 -1.78073"/>
    <general name="right_upper_leg_jy_act" joint="right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-22.2591 22.2591" biastype="affine" gainprm="186.477" biasprm="0 -178.073 -1.78073"/>
    <general name="right_upper_leg_jz_act" joint="right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-22.2591 22.2591" biastype="affine" gainprm="93.2387" biasprm="0 -178.073 -1.78073"/>
    <general name="right_lower_leg_jx_act" joint="right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-56.5487 56.5487" biastype="affine" gainprm="78.9568" biasprm="0 -452.389 -4.52389"/>
    <general name="right_lower_leg_jy_act" joint="right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-56.5487 56.5487" biastype="affine" gainprm="592.176" biasprm="0 -452.389 -4.52389"/>
    <general name="right_lower_leg_jz_act" joint="right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-56.5487 56.5487" biastype="affine" gainprm="78.9568" biasprm="0 -452.389 -4.52389"/>
    <general name="right_foot_jx_act" joint="right_foot_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-226.195 226.195" biastype="affine" gainprm="631.655" biasprm="0 -1809.56 -18.0956"/>
    <general name="right_foot_jy_act" joint="right_foot_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-226.195 226.195" biastype="affine" gainprm="1263.31" biasprm="0 -1809.56 -18.0956"/>
    <general name="right_foot_jz_act" joint="right_foot_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-226.195 226.195" biastype="affine" gainprm="473.741" biasprm="0 -1809.56 -18.0956"/>
  </actuator>

  <sensor>
    <contact geom1="floor" geom2="left_foot_geom" name="left_foot_floor"/>
    <contact geom1="floor" geom2="right_foot_geom" name="right_foot_floor"/>
    <contact geom1="floor" geom2="torso_geom" name="torso_floor"/>
    <contact geom1="floor" geom2="head_geom" name="head_floor"/>
  </sensor>
</mujoco>
