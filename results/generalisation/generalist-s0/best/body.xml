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
    <body name="torso" pos="0 0 0.612805">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.220424 0.485497" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="neck" pos="0.708503 0 0.223006">
        <joint name="neck_jx" stiffness="1133.02" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="neck_jy" stiffness="1133.02" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="neck_jz" stiffness="1133.02" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="neck_geom" size="0.0949542 0.0166667" pos="0.0117851 0 0.0117851" quat="0.382683 0 -0.92388 0" type="capsule" rgba="0.9 0.6 0.3 1"/>
        <site name="neck_site" pos="0.0117851 0 0.0117851"/>
        <body name="head" pos="0.162316 0 0.162316">
          <joint name="head_jx" stiffness="1288.54" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="head_jy" stiffness="1288.54" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="head_jz" stiffness="1288.54" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
          <geom name="head_geom" size="0.101261 0.0303714" pos="0.0303714 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
          <site name="head_site" pos="0.0303714 0 0"/>
        </body>
      </body>
      <body name="tail" pos="-0.703165 0 0.0792247">
        <joint name="tail_jx" stiffness="15.8016" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="tail_jy" stiffness="15.8016" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="tail_jz" stiffness="15.8016" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="tail_geom" size="0.0112136 0.592393" pos="-0.556667 0 0.20261" quat="0.573576 0 0.819152 0" type="capsule" rgba="0.7 0.4 0.3 1"/>
        <site name="tail_site" pos="-0.556667 0 0.20261"/>
      </body>
      <body name="front_left_upper_leg" pos="0.485497 0.220424 -0.163127">
        <joint name="front_left_upper_leg_jx" stiffness="363.686" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_left_upper_leg_jy" stiffness="363.686" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_left_upper_leg_jz" stiffness="363.686" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_left_upper_leg_geom" size="0.0537971 0.0915791" pos="0 0 -0.0915791" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_left_upper_leg_site" pos="0 0 -0.0915791"/>
        <body name="front_left_lower_leg" pos="0 0 -0.183158">
          <joint name="front_left_lower_leg_jx" stiffness="363.686" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_left_lower_leg_jy" stiffness="363.686" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_left_lower_leg_jz" stiffness="363.686" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_left_lower_leg_geom" size="0.0537971 0.106361" pos="0 0 -0.106361" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_left_lower_leg_site" pos="0 0 -0.106361"/>
        </body>
      </body>
      <body name="front_right_upper_leg" pos="0.485497 -0.220424 -0.163127">
        <joint name="front_right_upper_leg_jx" stiffness="363.686" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_right_upper_leg_jy" stiffness="363.686" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_right_upper_leg_jz" stiffness="363.686" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_right_upper_leg_geom" size="0.0537971 0.0915791" pos="0 0 -0.0915791" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_right_upper_leg_site" pos="0 0 -0.0915791"/>
        <body name="front_right_lower_leg" pos="0 0 -0.183158">
          <joint name="front_right_lower_leg_jx" stiffness="363.686" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_right_lower_leg_jy" stiffness="363.686" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_right_lower_leg_jz" stiffness="363.686" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_right_lower_leg_geom" size="0.0537971 0.106361" pos="0 0 -0.106361" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_right_lower_leg_site" pos="0 0 -0.106361"/>
        </body>
      </body>
      <body name="back_left_upper_leg" pos="-0.485497 0.220424 -0.157006">
        <joint name="back_left_upper_leg_jx" stiffness="316.687" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_left_upper_leg_jy" stiffness="316.687" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_left_upper_leg_jz" stiffness="316.687" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_left_upper_leg_geom" size="0.0502007 0.0747351" pos="0 0 -0.0747351" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_left_upper_leg_site" pos="0 0 -0.0747351"/>
        <body name="back_left_lower_leg" pos="0 0 -0.14947">
          <joint name="back_left_lower_leg_jx" stiffness="316.687" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_left_lower_leg_jy" stiffness="316.687" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_left_lower_leg_jz" stiffness="316.687" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_left_lower_leg_geom" size="0.0502007 0.128064" pos="0 0 -0.128064" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_left_lower_leg_site" pos="0 0 -0.128064"/>
        </body>
      </body>
      <body name="back_right_upper_leg" pos="-0.485497 -0.220424 -0.157006">
        <joint name="back_right_upper_leg_jx" stiffness="316.687" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_right_upper_leg_jy" stiffness="316.687" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_right_upper_leg_jz" stiffness="316.687" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_right_upper_leg_geom" size="0.0502007 0.0747351" pos="0 0 -0.0747351" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_right_upper_leg_site" pos="0 0 -0.0747351"/>
        <body name="back_right_lower_leg" pos="0 0 -0.14947">
          <joint name="back_right_lower_leg_jx" stiffness="316.687" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_right_lower_leg_jy" stiffness="316.687" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_right_lower_leg_jz" stiffness="316.687" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_right_lower_leg_geom" size="0.0502007 0.128064" pos="0 0 -0.128064" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_right_lower_leg_site" pos="0 0 -0.128064"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_jx_act" joint="neck_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.628 141.628" biastype="affine" gainprm="395.5" biasprm="0 -1133.02 -11.3302"/>
    <general name="neck_jy_act" joint="neck_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.628 141.628" biastype="affine" gainprm="889.874" biasprm="0 -1133.02 -11.3302"/>
    <general name="neck_jz_act" joint="neck_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.628 141.628" biastype="affine" gainprm="889.874" biasprm="0 -1133.02 -11.3302"/>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-161.067 161.067" biastype="affine" gainprm="449.785" biasprm="0 -1288.54 -12.8854"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-161.067 161.067" biastype="affine" gainprm="674.677" biasprm="0 -1288.54 -12.8854"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-161.067 161.067" biastype="affine" gainprm="674.677" biasprm="0 -1288.54 -12.8854"/>
    <general name="tail_jx_act" joint="tail_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-1.9752 1.9752" biastype="affine" gainprm="8.2737" biasprm="0 -15.8016 -0.158016"/>
    <general name="tail_jy_act" joint="tail_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-1.9752 1.9752" biastype="affine" gainprm="12.4105" biasprm="0 -15.8016 -0.158016"/>
    <general name="tail_jz_act" joint="tail_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-1.9752 1.9752" biastype="affine" gainprm="12.4105" biasprm="0 -15.8016 -0.158016"/>
    <general name="front_left_upper_leg_jx_act" joint="front_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="190.426" biasprm="0 -363.686 -3.63686"/>
    <general name="front_left_upper_leg_jy_act" joint="front_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="380.851" biasprm="0 -363.686 -3.63686"/>
    <general name="front_left_upper_leg_jz_act" joint="front_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="190.426" biasprm="0 -363.686 -3.63686"/>
    <general name="front_left_lower_leg_jx_act" joint="front_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="95.2129" biasprm="0 -363.686 -3.63686"/>
    <general name="front_left_lower_leg_jy_act" joint="front_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="476.064" biasprm="0 -363.686 -3.63686"/>
    <general name="front_left_lower_leg_jz_act" joint="front_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="95.2129" biasprm="0 -363.686 -3.63686"/>
    <general name="front_right_upper_leg_jx_act" joint="front_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="190.426" biasprm="0 -363.686 -3.63686"/>
    <general name="front_right_upper_leg_jy_act" joint="front_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="380.851" biasprm="0 -363.686 -3.63686"/>
    <general name="front_right_upper_leg_jz_act" joint="front_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="190.426" biasprm="0 -363.686 -3.63686"/>
    <general name="front_right_lower_leg_jx_act" joint="front_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="95.2129" biasprm="0 -363.686 -3.63686"/>
    <general name="front_right_lower_leg_jy_act" joint="front_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="476.064" biasprm="0 -363.686 -3.63686"/>
    <general name="front_right_lower_leg_jz_act" joint="front_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-45.4608 45.4608" biastype="affine" gainprm="95.2129" biasprm="0 -363.686 -3.63686"/>
    <general name="back_left_upper_leg_jx_act" joint="back_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="165.817" biasprm="0 -316.687 -3.16687"/>
    <general name="back_left_upper_leg_jy_act" joint="back_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="331.633" biasprm="0 -316.687 -3.16687"/>
    <general name="back_left_upper_leg_jz_act" joint="back_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="165.817" biasprm="0 -316.687 -3.16687"/>
    <general name="back_left_lower_leg_jx_act" joint="back_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="82.9083" biasprm="0 -316.687 -3.16687"/>
    <general name="back_left_lower_leg_jy_act" joint="back_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="414.542" biasprm="0 -316.687 -3.16687"/>
    <general name="back_left_lower_leg_jz_act" joint="back_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="82.9083" biasprm="0 -316.687 -3.16687"/>
    <general name="back_right_upper_leg_jx_act" joint="back_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="165.817" biasprm="0 -316.687 -3.16687"/>
    <general name="back_right_upper_leg_jy_act" joint="back_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="331.633" biasprm="0 -316.687 -3.16687"/>
    <general name="back_right_upper_leg_jz_act" joint="back_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="165.817" biasprm="0 -316.687 -3.16687"/>
    <general name="back_right_lower_leg_jx_act" joint="back_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="82.9083" biasprm="0 -316.687 -3.16687"/>
    <general name="back_right_lower_leg_jy_act" joint="back_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="414.542" biasprm="0 -316.687 -3.16687"/>
    <general name="back_right_lower_leg_jz_act" joint="back_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-39.5858 39.5858" biastype="affine" gainprm="82.9083" biasprm="0 -316.687 -3.16687"/>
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
