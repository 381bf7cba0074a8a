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
    <body name="torso" pos="0 0 0.710354">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.211038 0.854457" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="neck" pos="1.05473 0 0.200278">
        <joint name="neck_jx" stiffness="655.023" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="neck_jy" stiffness="655.023" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="neck_jz" stiffness="655.023" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="neck_geom" size="0.0721977 0.240331" pos="0.16994 0 0.16994" quat="0.382683 0 -0.92388 0" type="capsule" rgba="0.9 0.6 0.3 1"/>
        <site name="neck_site" pos="0.16994 0 0.16994"/>
        <body name="head" pos="0.413927 0 0.413927">
          <joint name="head_jx" stiffness="132.912" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="head_jy" stiffness="132.912" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="head_jz" stiffness="132.912" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
          <geom name="head_geom" size="0.032522 0.0501391" pos="0.0501391 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
          <site name="head_site" pos="0.0501391 0 0"/>
        </body>
      </body>
      <body name="tail" pos="-1.11292 0 0.0940745">
        <joint name="tail_jx" stiffness="515" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="tail_jy" stiffness="515" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="tail_jz" stiffness="515" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="tail_geom" size="0.0640175 0.511246" pos="-0.480415 0 0.174857" quat="0.573576 0 0.819152 0" type="capsule" rgba="0.7 0.4 0.3 1"/>
        <site name="tail_site" pos="-0.480415 0 0.174857"/>
      </body>
      <body name="front_left_upper_leg" pos="0.854457 0.211038 -0.184734">
        <joint name="front_left_upper_leg_jx" stiffness="605.805" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_left_upper_leg_jy" stiffness="605.805" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_left_upper_leg_jz" stiffness="605.805" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_left_upper_leg_geom" size="0.0694323 0.0995839" pos="0 0 -0.0995839" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_left_upper_leg_site" pos="0 0 -0.0995839"/>
        <body name="front_left_lower_leg" pos="0 0 -0.199168">
          <joint name="front_left_lower_leg_jx" stiffness="605.805" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_left_lower_leg_jy" stiffness="605.805" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_left_lower_leg_jz" stiffness="605.805" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_left_lower_leg_geom" size="0.0694323 0.12851" pos="0 0 -0.12851" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_left_lower_leg_site" pos="0 0 -0.12851"/>
        </body>
      </body>
      <body name="front_right_upper_leg" pos="0.854457 -0.211038 -0.184734">
        <joint name="front_right_upper_leg_jx" stiffness="605.805" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_right_upper_leg_jy" stiffness="605.805" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_right_upper_leg_jz" stiffness="605.805" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_right_upper_leg_geom" size="0.0694323 0.0995839" pos="0 0 -0.0995839" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_right_upper_leg_site" pos="0 0 -0.0995839"/>
        <body name="front_right_lower_leg" pos="0 0 -0.199168">
          <joint name="front_right_lower_leg_jx" stiffness="605.805" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_right_lower_leg_jy" stiffness="605.805" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_right_lower_leg_jz" stiffness="605.805" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_right_lower_leg_geom" size="0.0694323 0.12851" pos="0 0 -0.12851" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_right_lower_leg_site" pos="0 0 -0.12851"/>
        </body>
      </body>
      <body name="back_left_upper_leg" pos="-0.854457 0.211038 -0.202221">
        <joint name="back_left_upper_leg_jx" stiffness="829.506" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_left_upper_leg_jy" stiffness="829.506" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_left_upper_leg_jz" stiffness="829.506" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_left_upper_leg_geom" size="0.0812465 0.187231" pos="0 0 -0.187231" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_left_upper_leg_site" pos="0 0 -0.187231"/>
        <body name="back_left_lower_leg" pos="0 0 -0.374461">
          <joint name="back_left_lower_leg_jx" stiffness="829.506" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_left_lower_leg_jy" stiffness="829.506" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_left_lower_leg_jz" stiffness="829.506" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_left_lower_leg_geom" size="0.0812465 0.0262129" pos="0 0 -0.0262129" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_left_lower_leg_site" pos="0 0 -0.0262129"/>
        </body>
      </body>
      <body name="back_right_upper_leg" pos="-0.854457 -0.211038 -0.202221">
        <joint name="back_right_upper_leg_jx" stiffness="829.506" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_right_upper_leg_jy" stiffness="829.506" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_right_upper_leg_jz" stiffness="829.506" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_right_upper_leg_geom" size="0.0812465 0.187231" pos="0 0 -0.187231" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_right_upper_leg_site" pos="0 0 -0.187231"/>
        <body name="back_right_lower_leg" pos="0 0 -0.374461">
          <joint name="back_right_lower_leg_jx" stiffness="829.506" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_right_lower_leg_jy" stiffness="829.506" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_right_lower_leg_jz" stiffness="829.506" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_right_lower_leg_geom" size="0.0812465 0.0262129" pos="0 0 -0.0262129" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_right_lower_leg_site" pos="0 0 -0.0262129"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_jx_act" joint="neck_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-81.8779 81.8779" biastype="affine" gainprm="228.646" biasprm="0 -655.023 -6.55023"/>
    <general name="neck_jy_act" joint="neck_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-81.8779 81.8779" biastype="affine" gainprm="514.454" biasprm="0 -655.023 -6.55023"/>
    <general name="neck_jz_act" joint="neck_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-81.8779 81.8779" biastype="affine" gainprm="514.454" biasprm="0 -655.023 -6.55023"/>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.614 16.614" biastype="affine" gainprm="46.3951" biasprm="0 -132.912 -1.32912"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.614 16.614" biastype="affine" gainprm="69.5927" biasprm="0 -132.912 -1.32912"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-16.614 16.614" biastype="affine" gainprm="69.5927" biasprm="0 -132.912 -1.32912"/>
    <general name="tail_jx_act" joint="tail_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-64.375 64.375" biastype="affine" gainprm="269.654" biasprm="0 -515 -5.15"/>
    <general name="tail_jy_act" joint="tail_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-64.375 64.375" biastype="affine" gainprm="404.48" biasprm="0 -515 -5.15"/>
    <general name="tail_jz_act" joint="tail_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-64.375 64.375" biastype="affine" gainprm="404.48" biasprm="0 -515 -5.15"/>
    <general name="front_left_upper_leg_jx_act" joint="front_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="317.199" biasprm="0 -605.805 -6.05805"/>
    <general name="front_left_upper_leg_jy_act" joint="front_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="634.398" biasprm="0 -605.805 -6.05805"/>
    <general name="front_left_upper_leg_jz_act" joint="front_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="317.199" biasprm="0 -605.805 -6.05805"/>
    <general name="front_left_lower_leg_jx_act" joint="front_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="158.599" biasprm="0 -605.805 -6.05805"/>
    <general name="front_left_lower_leg_jy_act" joint="front_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="792.997" biasprm="0 -605.805 -6.05805"/>
    <general name="front_left_lower_leg_jz_act" joint="front_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="158.599" biasprm="0 -605.805 -6.05805"/>
    <general name="front_right_upper_leg_jx_act" joint="front_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="317.199" biasprm="0 -605.805 -6.05805"/>
    <general name="front_right_upper_leg_jy_act" joint="front_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="634.398" biasprm="0 -605.805 -6.05805"/>
    <general name="front_right_upper_leg_jz_act" joint="front_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="317.199" biasprm="0 -605.805 -6.05805"/>
    <general name="front_right_lower_leg_jx_act" joint="front_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="158.599" biasprm="0 -605.805 -6.05805"/>
    <general name="front_right_lower_leg_jy_act" joint="front_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="792.997" biasprm="0 -605.805 -6.05805"/>
    <general name="front_right_lower_leg_jz_act" joint="front_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-75.7257 75.7257" biastype="affine" gainprm="158.599" biasprm="0 -605.805 -6.05805"/>
    <general name="back_left_upper_leg_jx_act" joint="back_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="434.328" biasprm="0 -829.506 -8.29506"/>
    <general name="back_left_upper_leg_jy_act" joint="back_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="868.657" biasprm="0 -829.506 -8.29506"/>
    <general name="back_left_upper_leg_jz_act" joint="back_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="434.328" biasprm="0 -829.506 -8.29506"/>
    <general name="back_left_lower_leg_jx_act" joint="back_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="217.164" biasprm="0 -829.506 -8.29506"/>
    <general name="back_left_lower_leg_jy_act" joint="back_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="1085.82" biasprm="0 -829.506 -8.29506"/>
    <general name="back_left_lower_leg_jz_act" joint="back_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="217.164" biasprm="0 -829.506 -8.29506"/>
    <general name="back_right_upper_leg_jx_act" joint="back_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="434.328" biasprm="0 -829.506 -8.29506"/>
    <general name="back_right_upper_leg_jy_act" joint="back_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="868.657" biasprm="0 -829.506 -8.29506"/>
    <general name="back_right_upper_leg_jz_act" joint="back_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="434.328" biasprm="0 -829.506 -8.29506"/>
    <general name="back_right_lower_leg_jx_act" joint="back_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="217.164" biasprm="0 -829.506 -8.29506"/>
    <general name="back_right_lower_leg_jy_act" joint="back_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="1085.82" biasprm="0 -829.506 -8.29506"/>
    <general name="back_right_lower_leg_jz_act" joint="back_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-103.688 103.688" biastype="affine" gainprm="217.164" biasprm="0 -829.506 -8.29506"/>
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
