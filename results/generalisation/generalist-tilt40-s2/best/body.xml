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
    <body name="torso" pos="0 0 0.996599">
      <joint name="root" type="free"/>
      <geom name="torso_geom" size="0.241431 0.574624" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.85 0.45 0.25 1"/>
      <site name="torso_site"/>
      <camera name="track" quat="0.798105 0.584758 -0.0858242 -0.117137" pos="-1.5 -5 1.8" mode="trackcom"/>
      <camera name="side" quat="0.741453 0.671005 0 0" pos="0.3 -4.2 0.4" mode="trackcom"/>
      <body name="neck" pos="0.850676 0 0.276051">
        <joint name="neck_jx" stiffness="2788.54" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="neck_jy" stiffness="2788.54" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="neck_jz" stiffness="2788.54" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="neck_geom" size="0.148965 0.0438788" pos="0.031027 0 0.031027" quat="0.382683 0 -0.92388 0" type="capsule" rgba="0.9 0.6 0.3 1"/>
        <site name="neck_site" pos="0.031027 0 0.031027"/>
        <body name="head" pos="0.255327 0 0.255327">
          <joint name="head_jx" stiffness="1943.58" range="-0.349066 0.349066" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="head_jy" stiffness="1943.58" range="-0.523599 0.523599" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="head_jz" stiffness="1943.58" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
          <geom name="head_geom" size="0.124364 0.0403935" pos="0.0403935 0 0" quat="0.707107 0 -0.707107 0" type="capsule" rgba="0.95 0.7 0.35 1"/>
          <site name="head_site" pos="0.0403935 0 0"/>
        </body>
      </body>
      <body name="tail" pos="-0.825679 0 0.0913766">
        <joint name="tail_jx" stiffness="83.2342" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="tail_jy" stiffness="83.2342" range="-0.785398 0.785398" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="tail_jz" stiffness="83.2342" range="-0.785398 0.785398" armature="0.1" damping="1" limited="true"/>
        <geom name="tail_geom" size="0.0257363 0.127741" pos="-0.120037 0 0.04369" quat="0.573576 0 0.819152 0" type="capsule" rgba="0.7 0.4 0.3 1"/>
        <site name="tail_site" pos="-0.120037 0 0.04369"/>
      </body>
      <body name="front_left_upper_leg" pos="0.574624 0.241431 -0.211902">
        <joint name="front_left_upper_leg_jx" stiffness="800.289" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_left_upper_leg_jy" stiffness="800.289" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_left_upper_leg_jz" stiffness="800.289" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_left_upper_leg_geom" size="0.0798029 0.100579" pos="0 0 -0.100579" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_left_upper_leg_site" pos="0 0 -0.100579"/>
        <body name="front_left_lower_leg" pos="0 0 -0.201158">
          <joint name="front_left_lower_leg_jx" stiffness="800.289" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_left_lower_leg_jy" stiffness="800.289" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_left_lower_leg_jz" stiffness="800.289" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_left_lower_leg_geom" size="0.0798029 0.251868" pos="0 0 -0.251868" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_left_lower_leg_site" pos="0 0 -0.251868"/>
        </body>
      </body>
      <body name="front_right_upper_leg" pos="0.574624 -0.241431 -0.211902">
        <joint name="front_right_upper_leg_jx" stiffness="800.289" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="front_right_upper_leg_jy" stiffness="800.289" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="front_right_upper_leg_jz" stiffness="800.289" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="front_right_upper_leg_geom" size="0.0798029 0.100579" pos="0 0 -0.100579" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="front_right_upper_leg_site" pos="0 0 -0.100579"/>
        <body name="front_right_lower_leg" pos="0 0 -0.201158">
          <joint name="front_right_lower_leg_jx" stiffness="800.289" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="front_right_lower_leg_jy" stiffness="800.289" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="front_right_lower_leg_jz" stiffness="800.289" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="front_right_lower_leg_geom" size="0.0798029 0.251868" pos="0 0 -0.251868" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="front_right_lower_leg_site" pos="0 0 -0.251868"/>
        </body>
      </body>
      <body name="back_left_upper_leg" pos="-0.574624 0.241431 -0.234224">
        <joint name="back_left_upper_leg_jx" stiffness="1132.84" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_left_upper_leg_jy" stiffness="1132.84" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_left_upper_leg_jz" stiffness="1132.84" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_left_upper_leg_geom" size="0.0949466 0.0983783" pos="0 0 -0.0983783" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_left_upper_leg_site" pos="0 0 -0.0983783"/>
        <body name="back_left_lower_leg" pos="0 0 -0.196757">
          <joint name="back_left_lower_leg_jx" stiffness="1132.84" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_left_lower_leg_jy" stiffness="1132.84" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_left_lower_leg_jz" stiffness="1132.84" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_left_lower_leg_geom" size="0.0949466 0.235336" pos="0 0 -0.235336" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_left_lower_leg_site" pos="0 0 -0.235336"/>
        </body>
      </body>
      <body name="back_right_upper_leg" pos="-0.574624 -0.241431 -0.234224">
        <joint name="back_right_upper_leg_jx" stiffness="1132.84" range="-0.523599 0.523599" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
        <joint name="back_right_upper_leg_jy" stiffness="1132.84" range="-1.0472 1.0472" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
        <joint name="back_right_upper_leg_jz" stiffness="1132.84" range="-0.523599 0.523599" armature="0.1" damping="1" limited="true"/>
        <geom name="back_right_upper_leg_geom" size="0.0949466 0.0983783" pos="0 0 -0.0983783" type="capsule" rgba="0.35 0.55 0.8 1"/>
        <site name="back_right_upper_leg_site" pos="0 0 -0.0983783"/>
        <body name="back_right_lower_leg" pos="0 0 -0.196757">
          <joint name="back_right_lower_leg_jx" stiffness="1132.84" range="-0.261799 0.261799" armature="0.1" damping="1" axis="1 0 0" limited="true"/>
          <joint name="back_right_lower_leg_jy" stiffness="1132.84" range="-1.309 1.309" armature="0.1" damping="1" axis="0 1 0" limited="true"/>
          <joint name="back_right_lower_leg_jz" stiffness="1132.84" range="-0.261799 0.261799" armature="0.1" damping="1" limited="true"/>
          <geom name="back_right_lower_leg_geom" size="0.0949466 0.235336" pos="0 0 -0.235336" type="capsule" rgba="0.25 0.4 0.65 1"/>
          <site name="back_right_lower_leg_site" pos="0 0 -0.235336"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="neck_jx_act" joint="neck_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-348.567 348.567" biastype="affine" gainprm="973.384" biasprm="0 -2788.54 -27.8854"/>
    <general name="neck_jy_act" joint="neck_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-348.567 348.567" biastype="affine" gainprm="2190.11" biasprm="0 -2788.54 -27.8854"/>
    <general name="neck_jz_act" joint="neck_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-348.567 348.567" biastype="affine" gainprm="2190.11" biasprm="0 -2788.54 -27.8854"/>
    <general name="head_jx_act" joint="head_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-242.947 242.947" biastype="affine" gainprm="678.437" biasprm="0 -1943.58 -19.4358"/>
    <general name="head_jy_act" joint="head_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-242.947 242.947" biastype="affine" gainprm="1017.66" biasprm="0 -1943.58 -19.4358"/>
    <general name="head_jz_act" joint="head_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-242.947 242.947" biastype="affine" gainprm="1017.66" biasprm="0 -1943.58 -19.4358"/>
    <general name="tail_jx_act" joint="tail_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-10.4043 10.4043" biastype="affine" gainprm="43.5813" biasprm="0 -83.2342 -0.832342"/>
    <general name="tail_jy_act" joint="tail_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-10.4043 10.4043" biastype="affine" gainprm="65.372" biasprm="0 -83.2342 -0.832342"/>
    <general name="tail_jz_act" joint="tail_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-10.4043 10.4043" biastype="affine" gainprm="65.372" biasprm="0 -83.2342 -0.832342"/>
    <general name="front_left_upper_leg_jx_act" joint="front_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="419.03" biasprm="0 -800.289 -8.00289"/>
    <general name="front_left_upper_leg_jy_act" joint="front_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="838.061" biasprm="0 -800.289 -8.00289"/>
    <general name="front_left_upper_leg_jz_act" joint="front_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="419.03" biasprm="0 -800.289 -8.00289"/>
    <general name="front_left_lower_leg_jx_act" joint="front_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="209.515" biasprm="0 -800.289 -8.00289"/>
    <general name="front_left_lower_leg_jy_act" joint="front_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="1047.58" biasprm="0 -800.289 -8.00289"/>
    <general name="front_left_lower_leg_jz_act" joint="front_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="209.515" biasprm="0 -800.289 -8.00289"/>
    <general name="front_right_upper_leg_jx_act" joint="front_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="419.03" biasprm="0 -800.289 -8.00289"/>
    <general name="front_right_upper_leg_jy_act" joint="front_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="838.061" biasprm="0 -800.289 -8.00289"/>
    <general name="front_right_upper_leg_jz_act" joint="front_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="419.03" biasprm="0 -800.289 -8.00289"/>
    <general name="front_right_lower_leg_jx_act" joint="front_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="209.515" biasprm="0 -800.289 -8.00289"/>
    <general name="front_right_lower_leg_jy_act" joint="front_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="1047.58" biasprm="0 -800.289 -8.00289"/>
    <general name="front_right_lower_leg_jz_act" joint="front_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-100.036 100.036" biastype="affine" gainprm="209.515" biasprm="0 -800.289 -8.00289"/>
    <general name="back_left_upper_leg_jx_act" joint="back_left_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="593.154" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_left_upper_leg_jy_act" joint="back_left_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="1186.31" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_left_upper_leg_jz_act" joint="back_left_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="593.154" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_left_lower_leg_jx_act" joint="back_left_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="296.577" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_left_lower_leg_jy_act" joint="back_left_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="1482.89" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_left_lower_leg_jz_act" joint="back_left_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="296.577" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_right_upper_leg_jx_act" joint="back_right_upper_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="593.154" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_right_upper_leg_jy_act" joint="back_right_upper_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="1186.31" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_right_upper_leg_jz_act" joint="back_right_upper_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="593.154" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_right_lower_leg_jx_act" joint="back_right_lower_leg_jx" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="296.577" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_right_lower_leg_jy_act" joint="back_right_lower_leg_jy" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="1482.89" biasprm="0 -1132.84 -11.3284"/>
    <general name="back_right_lower_leg_jz_act" joint="back_right_lower_leg_jz" ctrlrange="-1 1" ctrllimited="true" forcelimited="true" forcerange="-141.605 141.605" biastype="affine" gainprm="296.577" biasprm="0 -1132.84 -11.3284"/>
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
