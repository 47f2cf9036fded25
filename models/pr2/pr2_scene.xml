<!--
  The PR2 on an empty floor: for tests, benchmarks and viewing. A scenario's
  world is composed the same way (include pr2.xml, add floor, lights, furniture
  and objects). Keyframes live here, not in pr2.xml, because a keyframe's qpos
  length is the whole model's nq.

  qpos order (nq 24): base_x base_y base_yaw torso_lift_joint head_pan_joint
  head_tilt_joint, r_ arm (7) r_gripper_l_finger_joint r_gripper_r_finger_joint,
  l_ arm (7) l_gripper_l_finger_joint l_gripper_r_finger_joint.
  ctrl order (nu 22): base_x base_y base_yaw torso_lift_joint head_pan_joint
  head_tilt_joint, r_ arm (7) r_gripper, l_ arm (7) l_gripper.
-->
<mujoco model="pr2_scene">
  <include file="pr2.xml"/>

  <asset>
    <texture name="scene_sky" type="skybox" builtin="gradient" rgb1="0.44 0.58 0.76" rgb2="0.86 0.87 0.88"
             width="32" height="192"/>
    <texture name="scene_grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.26 0.28 0.3"
             width="256" height="256"/>
    <material name="scene_floor" texture="scene_grid" texrepeat="8 8" reflectance="0"/>
  </asset>

  <worldbody>
    <light name="scene_sun" directional="true" pos="0 0 4" dir="0.3 0.2 -1" diffuse="0.7 0.7 0.7" specular="0.1 0.1 0.1"/>
    <geom name="floor" type="plane" size="6 6 0.05" material="scene_floor"/>
  </worldbody>

  <keyframe>
    <!-- Zero pose: arms straight forward at shoulder height, torso down,
         head level, grippers open. -->
    <key name="zero"
         qpos="0 0 0  0  0 0   0 0 0 0 0 0 0  0.045 0.045   0 0 0 0 0 0 0  0.045 0.045"
         ctrl="0 0 0  0  0 0   0 0 0 0 0 0 0  0.09          0 0 0 0 0 0 0  0.09"/>
    <!-- S8 pr2_tuck_arms: both arms tucked, grippers closed. -->
    <key name="tucked"
         qpos="0 0 0  0  0 0  -0.023593 1.10728 -1.5566882 -2.124408 -1.4175 -1.8417 0.21436  0 0
                              0.06024 1.248526 1.78907 -1.683386 -1.7343417 -0.0962141 -0.0864407  0 0"
         ctrl="0 0 0  0  0 0  -0.023593 1.10728 -1.5566882 -2.124408 -1.4175 -1.8417 0.21436  0
                              0.06024 1.248526 1.78907 -1.683386 -1.7343417 -0.0962141 -0.0864407  0"/>
    <!-- S8 pr2_tuck_arms: both arms untucked (raised to the sides, ready to
         manipulate), grippers open. -->
    <key name="untucked"
         qpos="0 0 0  0  0 0  -0.4 1.0 0.0 -2.05 0.0 -0.1 0.0  0.045 0.045   0.4 1.0 0.0 -2.05 0.0 -0.1 0.0  0.045 0.045"
         ctrl="0 0 0  0  0 0  -0.4 1.0 0.0 -2.05 0.0 -0.1 0.0  0.09          0.4 1.0 0.0 -2.05 0.0 -0.1 0.0  0.09"/>
  </keyframe>
</mujoco>
