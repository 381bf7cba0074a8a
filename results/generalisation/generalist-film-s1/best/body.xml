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
    <body name="torso" pos="0 0 0.537361">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.186523 0.856739" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="neck" pos="1.06046 0 0.203726">
        <joint name="neck_jx" stiffness="1296.88" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="neck_jy" stiffness="1296.88" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="neck_jz" stiffness="1296.88" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="neck_geom" size="0.101588 0.115416" pos="0.0816111 0 0.0816111" quat="0.382683 0 -0.92388 0" type="capsule" rgba="0.9 0.6 0.3 1"/>
        <site name="neck_site" pos="0.0816111 0 0.0816111"/>
        <body name="head" pos="0.250652 0 0.250652">
          <joint name="head_jx" stiffness="61.1319" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="head_jy" stiffness="61.1319" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="head_jz" stiffness="61.1319" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
          <geom name="head_geom" size="0.0220561 0.3" pos="0.3 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
          <site name="head_site" pos="0.3 0 0"/>
        </body>
      </body>
      <body name="tail" pos="-1.04715 0 0.0693035">
        <joint name="tail_jx" stiffness="32.6004" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="tail_jy" stiffness="32.6004" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="tail_jz" stiffness="32.6004" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="tail_geom" size="0.0161067 0.508475" pos="-0.47781 0 0.173909" quat="0.573576 0 0.819152 0" type="capsule" rgba="0.7 0.4 0.3 1"/>
        <site name="tail_site" pos="-0.47781 0 0.173909"/>
      </body>
      <body name="front_left_upper_leg" pos="0.856739 0.186523 -0.153576">
        <joint name="front_left_upper_leg_jx" stiffness="381.36" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_left_upper_leg_jy" stiffness="381.36" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_left_upper_leg_jz" stiffness="381.36" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_left_upper_leg_geom" size="0.0550887 0.0591533" pos="0 0 -0.0591533" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_left_upper_leg_site" pos="0 0 -0.0591533"/>
        <body name="front_left_lower_leg" pos="0 0 -0.118307">
          <joint name="front_left_lower_leg_jx" stiffness="381.36" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_left_lower_leg_jy" stiffness="381.36" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_left_lower_leg_jz" stiffness="381.36" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_left_lower_leg_geom" size="0.0550887 0.105195" pos="0 0 -0.105195" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_left_lower_leg_site" pos="0 0 -0.105195"/>
        </body>
      </body>
      <body name="front_right_upper_leg" pos="0.856739 -0.186523 -0.153576">
        <joint name="front_right_upper_leg_jx" stiffness="381.36" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_right_upper_leg_jy" stiffness="381.36" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_right_upper_leg_jz" stiffness="381.36" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_right_upper_leg_geom" size="0.0550887 0.0591533" pos="0 0 -0.0591533" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_right_upper_leg_site" pos="0 0 -0.0591533"/>
        <body name="front_right_lower_leg" pos="0 0 -0.118307">
          <joint name="front_right_lower_leg_jx" stiffness="381.36" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_right_lower_leg_jy" stiffness="381.36" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_right_lower_leg_jz" stiffness="381.36" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_right_lower_leg_geom" size="0.0550887 0.105195" pos="0 0 -0.105195" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_right_lower_leg_site" pos="0 0 -0.105195"/>
        </body>
      </body>
      <body name="back_left_upper_leg" pos="-0.856739 0.186523 -0.15774">
        <joint name="back_left_upper_leg_jx" stiffness="419.198" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_left_upper_leg_jy" stiffness="419.198" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_left_upper_leg_jz" stiffness="419.198" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_left_upper_leg_geom" size="0.057757 0.079499" pos="0 0 -0.079499" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_left_upper_leg_site" pos="0 0 -0.079499"/>
        <body name="back_left_lower_leg" pos="0 0 -0.158998">
          <joint name="back_left_lower_leg_jx" stiffness="419.198" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_left_lower_leg_jy" stiffness="419.198" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_left_lower_leg_jz" stiffness="419.198" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_left_lower_leg_geom" size="0.057757 0.0814329" pos="0 0 -0.0814329" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_left_lower_leg_site" pos="0 0 -0.0814329"/>
        </body>
      </body>
      <body name="back_right_upper_leg" pos="-0.856739 -0.186523 -0.15774">
        <joint name="back_right_upper_leg_jx" stiffness="419.198" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_right_upper_leg_jy" stiffness="419.198" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_right_upper_leg_jz" stiffness="419.198" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_right_upper_leg_geom" size="0.057757 0.079499" pos="0 0 -0.079499" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_right_upper_leg_site" pos="0 0 -0.079499"/>
        <body name="back_right_lower_leg" pos="0 0 -0.158998">
          <joint name="back_right_lower_leg_jx" stiffness="419.198" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_right_lower_leg_jy" stiffness="419.198" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_right_lower_leg_jz" stiffness="419.198" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_right_lower_leg_geom" size="0.057757 0.0814329" pos="0 0 -0.0814329" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_right_lower_leg_site" pos="0 0 -0.0814329"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_jx_act" joint="neck_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-162.109 162.109" biastype="affine" gainprm="452.695" biasprm="0 -1296.88 -12.9688"/>
    <general name="neck_jy_act" joint="neck_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-162.109 162.109" biastype="affine" gainprm="1018.56" biasprm="0 -1296.88 -12.9688"/>
    <general name="neck_jz_act" joint="neck_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-162.109 162.109" biastype="affine" gainprm="1018.56" biasprm="0 -1296.88 -12.9688"/>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-7.64149 7.64149" biastype="affine" gainprm="21.3391" biasprm="0 -61.1319 -0.611319"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-7.64149 7.64149" biastype="affine" gainprm="32.0086" biasprm="0 -61.1319 -0.611319"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-7.64149 7.64149" biastype="affine" gainprm="32.0086" biasprm="0 -61.1319 -0.611319"/>
    <general name="tail_jx_act" joint="tail_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-4.07505 4.07505" biastype="affine" gainprm="17.0695" biasprm="0 -32.6004 -0.326004"/>
    <general name="tail_jy_act" joint="tail_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-4.07505 4.07505" biastype="affine" gainprm="25.6043" biasprm="0 -32.6004 -0.326004"/>
    <general name="tail_jz_act" joint="tail_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-4.07505 4.07505" biastype="affine" gainprm="25.6043" biasprm="0 -32.6004 -0.326004"/>
    <general name="front_left_upper_leg_jx_act" joint="front_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="199.68" biasprm="0 -381.36 -3.8136"/>
    <general name="front_left_upper_leg_jy_act" joint="front_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="399.36" biasprm="0 -381.36 -3.8136"/>
    <general name="front_left_upper_leg_jz_act" joint="front_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="199.68" biasprm="0 -381.36 -3.8136"/>
    <general name="front_left_lower_leg_jx_act" joint="front_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="99.8399" biasprm="0 -381.36 -3.8136"/>
    <general name="front_left_lower_leg_jy_act" joint="front_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="499.2" biasprm="0 -381.36 -3.8136"/>
    <general name="front_left_lower_leg_jz_act" joint="front_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="99.8399" biasprm="0 -381.36 -3.8136"/>
    <general name="front_right_upper_leg_jx_act" joint="front_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="199.68" biasprm="0 -381.36 -3.8136"/>
    <general name="front_right_upper_leg_jy_act" joint="front_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="399.36" biasprm="0 -381.36 -3.8136"/>
    <general name="front_right_upper_leg_jz_act" joint="front_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="199.68" biasprm="0 -381.36 -3.8136"/>
    <general name="front_right_lower_leg_jx_act" joint="front_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="99.8399" biasprm="0 -381.36 -3.8136"/>
    <general name="front_right_lower_leg_jy_act" joint="front_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="499.2" biasprm="0 -381.36 -3.8136"/>
    <general name="front_right_lower_leg_jz_act" joint="front_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-47.6701 47.6701" biastype="affine" gainprm="99.8399" biasprm="0 -381.36 -3.8136"/>
    <general name="back_left_upper_leg_jx_act" joint="back_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="219.491" biasprm="0 -419.198 -4.19198"/>
    <general name="back_left_upper_leg_jy_act" joint="back_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="438.983" biasprm="0 -419.198 -4.19198"/>
    <general name="back_left_upper_leg_jz_act" joint="back_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="219.491" biasprm="0 -419.198 -4.19198"/>
    <general name="back_left_lower_leg_jx_act" joint="back_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="109.746" biasprm="0 -419.198 -4.19198"/>
    <general name="back_left_lower_leg_jy_act" joint="back_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="548.729" biasprm="0 -419.198 -4.19198"/>
    <general name="back_left_lower_leg_jz_act" joint="back_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="109.746" biasprm="0 -419.198 -4.19198"/>
    <general name="back_right_upper_leg_jx_act" joint="back_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="219.491" biasprm="0 -419.198 -4.19198"/>
    <general name="back_right_upper_leg_jy_act" joint="back_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="438.983" biasprm="0 -419.198 -4.19198"/>
    <general name="back_right_upper_leg_jz_act" joint="back_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="219.491" biasprm="0 -419.198 -4.19198"/>
    <general name="back_right_lower_leg_jx_act" joint="back_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="109.746" biasprm="0 -419.198 -4.19198"/>
    <general name="back_right_lower_leg_jy_act" joint="back_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="548.729" biasprm="0 -419.198 -4.19198"/>
    <general name="back_right_lower_leg_jz_act" joint="back_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-52.3997 52.3997" biastype="affine" gainprm="109.746" biasprm="0 -419.198 -4.19198"/>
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
