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
    <body name="torso" pos="0 0 1.20038">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.176006 0.662779" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="neck" pos="0.840808 0 0.178029">
        <joint name="neck_jx" stiffness="721.355" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="neck_jy" stiffness="721.355" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="neck_jz" stiffness="721.355" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="neck_geom" size="0.0757651 0.162058" pos="0.114593 0 0.114593" quat="0.382683 0 -0.92388 0" type="capsule" rgba="0.9 0.6 0.3 1"/>
        <site name="neck_site" pos="0.114593 0 0.114593"/>
        <body name="head" pos="0.395064 0 0.395064">
          <joint name="head_jx" stiffness="3169.85" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="head_jy" stiffness="3169.85" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="head_jz" stiffness="3169.85" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
          <geom name="head_geom" size="0.158823 0.0740381" pos="0.0740381 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
          <site name="head_site" pos="0.0740381 0 0"/>
        </body>
      </body>
      <body name="tail" pos="-0.870881 0 0.0757427">
        <joint name="tail_jx" stiffness="259.597" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="tail_jy" stiffness="259.597" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="tail_jz" stiffness="259.597" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="tail_geom" size="0.0454511 0.328314" pos="-0.308514 0 0.11229" quat="0.573576 0 0.819152 0" type="capsule" rgba="0.7 0.4 0.3 1"/>
        <site name="tail_site" pos="-0.308514 0 0.11229"/>
      </body>
      <body name="front_left_upper_leg" pos="0.662779 0.176006 -0.197782">
        <joint name="front_left_upper_leg_jx" stiffness="989.809" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_left_upper_leg_jy" stiffness="989.809" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_left_upper_leg_jz" stiffness="989.809" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_left_upper_leg_geom" size="0.0887505 0.20139" pos="0 0 -0.20139" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_left_upper_leg_site" pos="0 0 -0.20139"/>
        <body name="front_left_lower_leg" pos="0 0 -0.402779">
          <joint name="front_left_lower_leg_jx" stiffness="989.809" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_left_lower_leg_jy" stiffness="989.809" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_left_lower_leg_jz" stiffness="989.809" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_left_lower_leg_geom" size="0.0887505 0.255532" pos="0 0 -0.255532" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_left_lower_leg_site" pos="0 0 -0.255532"/>
        </body>
      </body>
      <body name="front_right_upper_leg" pos="0.662779 -0.176006 -0.197782">
        <joint name="front_right_upper_leg_jx" stiffness="989.809" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_right_upper_leg_jy" stiffness="989.809" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_right_upper_leg_jz" stiffness="989.809" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_right_upper_leg_geom" size="0.0887505 0.20139" pos="0 0 -0.20139" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_right_upper_leg_site" pos="0 0 -0.20139"/>
        <body name="front_right_lower_leg" pos="0 0 -0.402779">
          <joint name="front_right_lower_leg_jx" stiffness="989.809" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_right_lower_leg_jy" stiffness="989.809" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_right_lower_leg_jz" stiffness="989.809" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_right_lower_leg_geom" size="0.0887505 0.255532" pos="0 0 -0.255532" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_right_lower_leg_site" pos="0 0 -0.255532"/>
        </body>
      </body>
      <body name="back_left_upper_leg" pos="-0.662779 0.176006 -0.149154">
        <joint name="back_left_upper_leg_jx" stiffness="375.994" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_left_upper_leg_jy" stiffness="375.994" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_left_upper_leg_jz" stiffness="375.994" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_left_upper_leg_geom" size="0.0546998 0.235164" pos="0 0 -0.235164" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_left_upper_leg_site" pos="0 0 -0.235164"/>
        <body name="back_left_lower_leg" pos="0 0 -0.470327">
          <joint name="back_left_lower_leg_jx" stiffness="375.994" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_left_lower_leg_jy" stiffness="375.994" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_left_lower_leg_jz" stiffness="375.994" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_left_lower_leg_geom" size="0.0546998 0.263097" pos="0 0 -0.263097" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_left_lower_leg_site" pos="0 0 -0.263097"/>
        </body>
      </body>
      <body name="back_right_upper_leg" pos="-0.662779 -0.176006 -0.149154">
        <joint name="back_right_upper_leg_jx" stiffness="375.994" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_right_upper_leg_jy" stiffness="375.994" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_right_upper_leg_jz" stiffness="375.994" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_right_upper_leg_geom" size="0.0546998 0.235164" pos="0 0 -0.235164" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_right_upper_leg_site" pos="0 0 -0.235164"/>
        <body name="back_right_lower_leg" pos="0 0 -0.470327">
          <joint name="back_right_lower_leg_jx" stiffness="375.994" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_right_lower_leg_jy" stiffness="375.994" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_right_lower_leg_jz" stiffness="375.994" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_right_lower_leg_geom" size="0.0546998 0.263097" pos="0 0 -0.263097" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_right_lower_leg_site" pos="0 0 -0.263097"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_jx_act" joint="neck_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-90.1693 90.1693" biastype="affine" gainprm="251.8" biasprm="0 -721.355 -7.21355"/>
    <general name="neck_jy_act" joint="neck_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-90.1693 90.1693" biastype="affine" gainprm="566.551" biasprm="0 -721.355 -7.21355"/>
    <general name="neck_jz_act" joint="neck_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-90.1693 90.1693" biastype="affine" gainprm="566.551" biasprm="0 -721.355 -7.21355"/>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-396.231 396.231" biastype="affine" gainprm="1106.49" biasprm="0 -3169.85 -31.6985"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-396.231 396.231" biastype="affine" gainprm="1659.73" biasprm="0 -3169.85 -31.6985"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-396.231 396.231" biastype="affine" gainprm="1659.73" biasprm="0 -3169.85 -31.6985"/>
    <general name="tail_jx_act" joint="tail_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-32.4496 32.4496" biastype="affine" gainprm="135.925" biasprm="0 -259.597 -2.59597"/>
    <general name="tail_jy_act" joint="tail_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-32.4496 32.4496" biastype="affine" gainprm="203.887" biasprm="0 -259.597 -2.59597"/>
    <general name="tail_jz_act" joint="tail_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-32.4496 32.4496" biastype="affine" gainprm="203.887" biasprm="0 -259.597 -2.59597"/>
    <general name="front_left_upper_leg_jx_act" joint="front_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="518.263" biasprm="0 -989.809 -9.89809"/>
    <general name="front_left_upper_leg_jy_act" joint="front_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="1036.53" biasprm="0 -989.809 -9.89809"/>
    <general name="front_left_upper_leg_jz_act" joint="front_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="518.263" biasprm="0 -989.809 -9.89809"/>
    <general name="front_left_lower_leg_jx_act" joint="front_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="259.131" biasprm="0 -989.809 -9.89809"/>
    <general name="front_left_lower_leg_jy_act" joint="front_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="1295.66" biasprm="0 -989.809 -9.89809"/>
    <general name="front_left_lower_leg_jz_act" joint="front_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="259.131" biasprm="0 -989.809 -9.89809"/>
    <general name="front_right_upper_leg_jx_act" joint="front_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="518.263" biasprm="0 -989.809 -9.89809"/>
    <general name="front_right_upper_leg_jy_act" joint="front_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="1036.53" biasprm="0 -989.809 -9.89809"/>
    <general name="front_right_upper_leg_jz_act" joint="front_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="518.263" biasprm="0 -989.809 -9.89809"/>
    <general name="front_right_lower_leg_jx_act" joint="front_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="259.131" biasprm="0 -989.809 -9.89809"/>
    <general name="front_right_lower_leg_jy_act" joint="front_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="1295.66" biasprm="0 -989.809 -9.89809"/>
    <general name="front_right_lower_leg_jz_act" joint="front_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-123.726 123.726" biastype="affine" gainprm="259.131" biasprm="0 -989.809 -9.89809"/>
    <general name="back_left_upper_leg_jx_act" joint="back_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="196.87" biasprm="0 -375.994 -3.75994"/>
    <general name="back_left_upper_leg_jy_act" joint="back_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="393.74" biasprm="0 -375.994 -3.75994"/>
    <general name="back_left_upper_leg_jz_act" joint="back_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="196.87" biasprm="0 -375.994 -3.75994"/>
    <general name="back_left_lower_leg_jx_act" joint="back_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="98.4351" biasprm="0 -375.994 -3.75994"/>
    <general name="back_left_lower_leg_jy_act" joint="back_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="492.175" biasprm="0 -375.994 -3.75994"/>
    <general name="back_left_lower_leg_jz_act" joint="back_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="98.4351" biasprm="0 -375.994 -3.75994"/>
    <general name="back_right_upper_leg_jx_act" joint="back_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="196.87" biasprm="0 -375.994 -3.75994"/>
    <general name="back_right_upper_leg_jy_act" joint="back_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="393.74" biasprm="0 -375.994 -3.75994"/>
    <general name="back_right_upper_leg_jz_act" joint="back_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="196.87" biasprm="0 -375.994 -3.75994"/>
    <general name="back_right_lower_leg_jx_act" joint="back_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="98.4351" biasprm="0 -375.994 -3.75994"/>
    <general name="back_right_lower_leg_jy_act" joint="back_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="492.175" biasprm="0 -375.994 -3.75994"/>
    <general name="back_right_lower_leg_jz_act" joint="back_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-46.9993 46.9993" biastype="affine" gainprm="98.4351" biasprm="0 -375.994 -3.75994"/>
  </actuator>

  <sensor>
    <contact geom1="floor" geom2="front_left_lower_leg_geom" name="front_left_lower_leg_floor"/>
    <contact geom1="floor" geom2="front_right_lower_leg_geom" name="front_right_lower_leg_floor"/>
    <contact geom1="floor" geom2="back_left_lower_leg_geom" name="back_left_lower_leg_floor"/>
    <contact geom1="floor" geom2="back_right_lower_leg_geom" name="back_right_lower_leg_floor"/>
    <contact geom1="floor" geom2="torso_geom" name="torso_floor"/>
    <contact geom1="floor" geom2="head_geom" name="head_floor"/>
  </sensor>
</mujoco>
