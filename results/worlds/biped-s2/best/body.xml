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
    <body name="torso" pos="0 0 1.29048">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.139493 0.111456" quat="0 1 0 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="head" pos="0 0 0.31332">
        <joint name="head_jx" stiffness="488.849" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="head_jy" stiffness="488.849" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="head_jz" stiffness="488.849" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="head_geom" size="0.062371 0.0430678" pos="0 0 0.0430678" quat="0 1 0 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
        <site name="head_site" pos="0 0 0.0430678"/>
      </body>
      <body name="left_upper_leg" pos="0 0.0697465 -0.250949">
        <joint name="left_upper_leg_jx" stiffness="153.938" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="left_upper_leg_jy" stiffness="153.938" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="left_upper_leg_jz" stiffness="153.938" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="left_upper_leg_geom" size="0.035 0.1" pos="0 0 -0.1" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="left_upper_leg_site" pos="0 0 -0.1"/>
        <body name="left_lower_leg" pos="0 0 -0.2">
          <joint name="left_lower_leg_jx" stiffness="132.471" range="-0.174533 0.174533" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="left_lower_leg_jy" stiffness="132.471" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="left_lower_leg_jz" stiffness="132.471" range="-0.174533 0.174533" armature="0.1" damping="1" limited="true"/>
          <geom name="left_lower_leg_geom" size="0.032468 0.4" pos="0 0 -0.4" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="left_lower_leg_site" pos="0 0 -0.4"/>
          <body name="left_foot" pos="0 0 -0.8">
            <joint name="left_foot_jx" stiffness="196.35" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
            <joint name="left_foot_jy" stiffness="196.35" range="-0.698132 0.698132" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
            <joint name="left_foot_jz" stiffness="196.35" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
            <geom name="left_foot_geom" size="0.0395285 0.237401" pos="0.118701 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.2 0.3 0.5 1"/>
            <site name="left_foot_site" pos="0.118701 0 0"/>
          </body>
        </body>
      </body>
      <body name="right_upper_leg" pos="0 -0.0697465 -0.250949">
        <joint name="right_upper_leg_jx" stiffness="153.938" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="right_upper_leg_jy" stiffness="153.938" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="right_upper_leg_jz" stiffness="153.938" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="right_upper_leg_geom" size="0.035 0.1" pos="0 0 -0.1" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="right_upper_leg_site" pos="0 0 -0.1"/>
        <body name="right_lower_leg" pos="0 0 -0.2">
          <joint name="right_lower_leg_jx" stiffness="132.471" range="-0.174533 0.174533" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="right_lower_leg_jy" stiffness="132.471" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="right_lower_leg_jz" stiffness="132.471" range="-0.174533 0.174533" armature="0.1" damping="1" limited="true"/>
          <geom name="right_lower_leg_geom" size="0.032468 0.4" pos="0 0 -0.4" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="right_lower_leg_site" pos="0 0 -0.4"/>
          <body name="right_foot" pos="0 0 -0.8">
            <joint name="right_foot_jx" stiffness="196.35" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
            <joint name="right_foot_jy" stiffness="196.35" range="-0.698132 0.698132" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
            <joint name="right_foot_jz" stiffness="196.35" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
            <geom name="right_foot_geom" size="0.0395285 0.237401" pos="0.118701 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.2 0.3 0.5 1"/>
            <site name="right_foot_site" pos="0.118701 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-61.1061 61.1061" biastype="affine" gainprm="170.641" biasprm="0 -488.849 -4.88849"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-61.1061 61.1061" biastype="affine" gainprm="255.961" biasprm="0 -488.849 -4.88849"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-61.1061 61.1061" biastype="affine" gainprm="255.961" biasprm="0 -488.849 -4.88849"/>
    <general name="left_upper_leg_jx_act" joint="left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-19.2423 19.2423" biastype="affine" gainprm="80.6018" biasprm="0 -153.938 -1.53938"/>
    <general name="left_upper_leg_jy_act" joint="left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-19.2423 19.2423" biastype="affine" gainprm="161.204" biasprm="0 -153.938 -1.53938"/>
    <general name="left_upper_leg_jz_act" joint="left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-19.2423 19.2423" biastype="affine" gainprm="80.6018" biasprm="0 -153.938 -1.53938"/>
    <general name="left_lower_leg_jx_act" joint="left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.5589 16.5589" biastype="affine" gainprm="23.1206" biasprm="0 -132.471 -1.32471"/>
    <general name="left_lower_leg_jy_act" joint="left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.5589 16.5589" biastype="affine" gainprm="173.405" biasprm="0 -132.471 -1.32471"/>
    <general name="left_lower_leg_jz_act" joint="left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.5589 16.5589" biastype="affine" gainprm="23.1206" biasprm="0 -132.471 -1.32471"/>
    <general name="left_foot_jx_act" joint="left_foot_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-24.5438 24.5438" biastype="affine" gainprm="68.5391" biasprm="0 -196.35 -1.9635"/>
    <general name="left_foot_jy_act" joint="left_foot_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-24.5438 24.5438" biastype="affine" gainprm="137.078" biasprm="0 -196.35 -1.9635"/>
    <general name="left_foot_jz_act" joint="left_foot_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-24.5438 24.5438" biastype="affine" gainprm="51.4044" biasprm="0 -196.35 -1.9635"/>
    <general name="right_upper_leg_jx_act" joint="right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-19.2423 19.2423" biastype="affine" gainprm="80.6018" biasprm="0 -153.938 -1.53938"/>
    <general name="right_upper_leg_jy_act" joint="right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-19.2423 19.2423" biastype="affine" gainprm="161.204" biasprm="0 -153.938 -1.53938"/>
    <general name="right_upper_leg_jz_act" joint="right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-19.2423 19.2423" biastype="affine" gainprm="80.6018" biasprm="0 -153.938 -1.53938"/>
    <general name="right_lower_leg_jx_act" joint="right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.5589 16.5589" biastype="affine" gainprm="23.1206" biasprm="0 -132.471 -1.32471"/>
    <general name="right_lower_leg_jy_act" joint="right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.5589 16.5589" biastype="affine" gainprm="173.405" biasprm="0 -132.471 -1.32471"/>
    <general name="right_lower_leg_jz_act" joint="right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.5589 16.5589" biastype="affine" gainprm="23.1206" biasprm="0 -132.471 -1.32471"/>
    <general name="right_foot_jx_act" joint="right_foot_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-24.5438 24.5438" biastype="affine" gainprm="68.5391" biasprm="0 -196.35 -1.9635"/>
    <general name="right_foot_jy_act" joint="right_foot_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-24.5438 24.5438" biastype="affine" gainprm="137.078" biasprm="0 -196.35 -1.9635"/>
    <general name="right_foot_jz_act" joint="right_foot_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-24.5438 24.5438" biastype="affine" gainprm="51.4044" biasprm="0 -196.35 -1.9635"/>
  </actuator>

  <sensor>
    <contact geom1="floor" geom2="left_foot_geom" name="left_foot_floor"/>
    <contact geom1="floor" geom2="right_foot_geom" name="right_foot_floor"/>
    <contact geom1="floor" geom2="torso_geom" name="torso_floor"/>
    <contact geom1="floor" geom2="head_geom" name="head_floor"/>
  </sensor>
</mujoco>
