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
    <body name="torso" pos="0 0 1.19106">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.161785 0.218688" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="neck" pos="0.383245 0 0.164557">
        <joint name="neck_jx" stiffness="632.286" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="neck_jy" stiffness="632.286" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="neck_jz" stiffness="632.286" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="neck_geom" size="0.0709336 0.45" pos="0.318198 0 0.318198" quat="0.382683 0 -0.92388 0" type="capsule" rgba="0.9 0.6 0.3 1"/>
        <site name="neck_site" pos="0.318198 0 0.318198"/>
        <body name="head" pos="0.774243 0 0.774243">
          <joint name="head_jx" stiffness="1932.58" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="head_jy" stiffness="1932.58" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="head_jz" stiffness="1932.58" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
          <geom name="head_geom" size="0.124012 0.086996" pos="0.086996 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
          <site name="head_site" pos="0.086996 0 0"/>
        </body>
      </body>
      <body name="tail" pos="-0.445893 0 0.0826956">
        <joint name="tail_jx" stiffness="804.266" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="tail_jy" stiffness="804.266" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="tail_jz" stiffness="804.266" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="tail_geom" size="0.0800009 0.75" pos="-0.704769 0 0.256515" quat="0.573576 0 0.819152 0" type="capsule" rgba="0.7 0.4 0.3 1"/>
        <site name="tail_site" pos="-0.704769 0 0.256515"/>
      </body>
      <body name="front_left_upper_leg" pos="0.218688 0.161785 -0.164939">
        <joint name="front_left_upper_leg_jx" stiffness="602.713" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_left_upper_leg_jy" stiffness="602.713" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_left_upper_leg_jz" stiffness="602.713" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_left_upper_leg_geom" size="0.0692548 0.229946" pos="0 0 -0.229946" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_left_upper_leg_site" pos="0 0 -0.229946"/>
        <body name="front_left_lower_leg" pos="0 0 -0.459892">
          <joint name="front_left_lower_leg_jx" stiffness="602.713" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_left_lower_leg_jy" stiffness="602.713" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_left_lower_leg_jz" stiffness="602.713" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_left_lower_leg_geom" size="0.0692548 0.248484" pos="0 0 -0.248484" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_left_lower_leg_site" pos="0 0 -0.248484"/>
        </body>
      </body>
      <body name="front_right_upper_leg" pos="0.218688 -0.161785 -0.164939">
        <joint name="front_right_upper_leg_jx" stiffness="602.713" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_right_upper_leg_jy" stiffness="602.713" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_right_upper_leg_jz" stiffness="602.713" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_right_upper_leg_geom" size="0.0692548 0.229946" pos="0 0 -0.229946" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_right_upper_leg_site" pos="0 0 -0.229946"/>
        <body name="front_right_lower_leg" pos="0 0 -0.459892">
          <joint name="front_right_lower_leg_jx" stiffness="602.713" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_right_lower_leg_jy" stiffness="602.713" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_right_lower_leg_jz" stiffness="602.713" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_right_lower_leg_geom" size="0.0692548 0.248484" pos="0 0 -0.248484" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_right_lower_leg_site" pos="0 0 -0.248484"/>
        </body>
      </body>
      <body name="back_left_upper_leg" pos="-0.218688 0.161785 -0.201806">
        <joint name="back_left_upper_leg_jx" stiffness="1179.08" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_left_upper_leg_jy" stiffness="1179.08" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_left_upper_leg_jz" stiffness="1179.08" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_left_upper_leg_geom" size="0.0968651 0.211941" pos="0 0 -0.211941" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_left_upper_leg_site" pos="0 0 -0.211941"/>
        <body name="back_left_lower_leg" pos="0 0 -0.423881">
          <joint name="back_left_lower_leg_jx" stiffness="1179.08" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_left_lower_leg_jy" stiffness="1179.08" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_left_lower_leg_jz" stiffness="1179.08" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_left_lower_leg_geom" size="0.0968651 0.234252" pos="0 0 -0.234252" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_left_lower_leg_site" pos="0 0 -0.234252"/>
        </body>
      </body>
      <body name="back_right_upper_leg" pos="-0.218688 -0.161785 -0.201806">
        <joint name="back_right_upper_leg_jx" stiffness="1179.08" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_right_upper_leg_jy" stiffness="1179.08" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_right_upper_leg_jz" stiffness="1179.08" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_right_upper_leg_geom" size="0.0968651 0.211941" pos="0 0 -0.211941" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_right_upper_leg_site" pos="0 0 -0.211941"/>
        <body name="back_right_lower_leg" pos="0 0 -0.423881">
          <joint name="back_right_lower_leg_jx" stiffness="1179.08" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_right_lower_leg_jy" stiffness="1179.08" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_right_lower_leg_jz" stiffness="1179.08" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_right_lower_leg_geom" size="0.0968651 0.234252" pos="0 0 -0.234252" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_right_lower_leg_site" pos="0 0 -0.234252"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_jx_agonist" joint="neck_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.349066 0.349066" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="neck_jx_antagonist" joint="neck_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.349066 0.349066" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="neck_jy_agonist" joint="neck_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="neck_jy_antagonist" joint="neck_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="neck_jz_agonist" joint="neck_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="neck_jz_antagonist" joint="neck_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 79.0358 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="head_jx_agonist" joint="head_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.349066 0.349066" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="head_jx_antagonist" joint="head_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.349066 0.349066" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="head_jy_agonist" joint="head_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="head_jy_antagonist" joint="head_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="head_jz_agonist" joint="head_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="head_jz_antagonist" joint="head_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 241.572 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="tail_jx_agonist" joint="tail_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="tail_jx_antagonist" joint="tail_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="tail_jy_agonist" joint="tail_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="tail_jy_antagonist" joint="tail_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="tail_jz_agonist" joint="tail_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="tail_jz_antagonist" joint="tail_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.785398 0.785398" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 100.533 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_upper_leg_jx_agonist" joint="front_left_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_upper_leg_jx_antagonist" joint="front_left_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_upper_leg_jy_agonist" joint="front_left_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_upper_leg_jy_antagonist" joint="front_left_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_upper_leg_jz_agonist" joint="front_left_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_upper_leg_jz_antagonist" joint="front_left_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_lower_leg_jx_agonist" joint="front_left_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_lower_leg_jx_antagonist" joint="front_left_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_lower_leg_jy_agonist" joint="front_left_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_lower_leg_jy_antagonist" joint="front_left_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_lower_leg_jz_agonist" joint="front_left_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_left_lower_leg_jz_antagonist" joint="front_left_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_upper_leg_jx_agonist" joint="front_right_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_upper_leg_jx_antagonist" joint="front_right_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_upper_leg_jy_agonist" joint="front_right_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_upper_leg_jy_antagonist" joint="front_right_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_upper_leg_jz_agonist" joint="front_right_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_upper_leg_jz_antagonist" joint="front_right_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_lower_leg_jx_agonist" joint="front_right_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_lower_leg_jx_antagonist" joint="front_right_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_lower_leg_jy_agonist" joint="front_right_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_lower_leg_jy_antagonist" joint="front_right_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_lower_leg_jz_agonist" joint="front_right_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="front_right_lower_leg_jz_antagonist" joint="front_right_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 75.3391 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_upper_leg_jx_agonist" joint="back_left_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_upper_leg_jx_antagonist" joint="back_left_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_upper_leg_jy_agonist" joint="back_left_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_upper_leg_jy_antagonist" joint="back_left_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_upper_leg_jz_agonist" joint="back_left_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_upper_leg_jz_antagonist" joint="back_left_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_lower_leg_jx_agonist" joint="back_left_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_lower_leg_jx_antagonist" joint="back_left_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_lower_leg_jy_agonist" joint="back_left_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_lower_leg_jy_antagonist" joint="back_left_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_lower_leg_jz_agonist" joint="back_left_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_left_lower_leg_jz_antagonist" joint="back_left_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_upper_leg_jx_agonist" joint="back_right_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_upper_leg_jx_antagonist" joint="back_right_upper_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_upper_leg_jy_agonist" joint="back_right_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_upper_leg_jy_antagonist" joint="back_right_upper_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.0472 1.0472" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_upper_leg_jz_agonist" joint="back_right_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_upper_leg_jz_antagonist" joint="back_right_upper_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.523599 0.523599" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_lower_leg_jx_agonist" joint="back_right_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_lower_leg_jx_antagonist" joint="back_right_lower_leg_jx" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_lower_leg_jy_agonist" joint="back_right_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_lower_leg_jy_antagonist" joint="back_right_lower_leg_jy" ctrlrange="0 1" ctrllimited="true" lengthrange="-1.309 1.309" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_lower_leg_jz_agonist" joint="back_right_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" gear="-1" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
    <general name="back_right_lower_leg_jz_antagonist" joint="back_right_lower_leg_jz" ctrlrange="0 1" ctrllimited="true" lengthrange="-0.261799 0.261799" dyntype="muscle" dynprm="0.02 0.08" gaintype="muscle" biastype="muscle" gainprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2" biasprm="0.75 1.05 147.385 200 0.5 1.6 1.5 1.3 1.2"/>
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
