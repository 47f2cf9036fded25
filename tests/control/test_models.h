#pragma once

#include <string>
#include <string_view>

namespace roboflow::control::fixtures {

// A small stand-in for the PR2: a planar base, a torso lift and one right
// arm with the PR2's joint names, axes, limits and link lengths, position
// servos, and a two-finger gripper (one tendon actuator, fingers mirrored by
// a joint equality). `world_extra` is spliced into <worldbody> (tables,
// blocks). Small enough that every control test can build it in a millisecond.
inline std::string SevenDofArmXml(std::string_view world_extra = "") {
  std::string xml = R"(
<mujoco model="seven_dof_arm">
  <compiler angle="radian"/>
  <option timestep="0.002" cone="elliptic" impratio="10"/>
  <size nconmax="200" njmax="800"/>
  <default>
    <joint damping="5" armature="0.05"/>
    <geom contype="1" conaffinity="1" friction="1 0.005 0.0001"/>
    <position kp="600" ctrllimited="false"/>
    <!-- Robot geoms touch the world, never each other. -->
    <default class="robot">
      <geom contype="2" conaffinity="1"/>
    </default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="base_footprint" pos="0 0 0" childclass="robot">
      <joint name="base_x" type="slide" axis="1 0 0" damping="1000"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="1000"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" damping="1000"/>
      <geom name="base" type="box" size="0.3 0.3 0.12" pos="0 0 0.17" mass="100"/>
      <body name="torso_lift_link" pos="-0.05 0 0.790675">
        <joint name="torso_lift_joint" type="slide" axis="0 0 1" range="0 0.33" limited="true" damping="2000"/>
        <geom type="box" size="0.1 0.15 0.3" pos="-0.1 0 -0.2" mass="30" contype="0" conaffinity="0"/>
        <body name="r_shoulder_pan_link" pos="0 -0.188 0">
          <joint name="r_shoulder_pan_joint" axis="0 0 1" range="-2.2853981634 0.714601836603" limited="true"/>
          <geom type="cylinder" size="0.06 0.1" mass="4" contype="0" conaffinity="0"/>
          <body name="r_shoulder_lift_link" pos="0.1 0 0">
            <joint name="r_shoulder_lift_joint" axis="0 1 0" range="-0.5236 1.3963" limited="true"/>
            <geom type="sphere" size="0.05" mass="2" contype="0" conaffinity="0"/>
            <body name="r_upper_arm_roll_link">
              <joint name="r_upper_arm_roll_joint" axis="1 0 0" range="-3.9 0.8" limited="true"/>
              <geom type="capsule" fromto="0.05 0 0 0.35 0 0" size="0.045" mass="3"/>
              <body name="r_elbow_flex_link" pos="0.4 0 0">
                <joint name="r_elbow_flex_joint" axis="0 1 0" range="-2.3213 0" limited="true"/>
                <geom type="sphere" size="0.04" mass="1" contype="0" conaffinity="0"/>
                <body name="r_forearm_roll_link">
                  <joint name="r_forearm_roll_joint" axis="1 0 0" limited="false"/>
                  <geom type="capsule" fromto="0.05 0 0 0.27 0 0" size="0.04" mass="2"/>
                  <body name="r_wrist_flex_link" pos="0.321 0 0">
                    <joint name="r_wrist_flex_joint" axis="0 1 0" range="-2.18 0" limited="true"/>
                    <geom type="sphere" size="0.03" mass="0.5" contype="0" conaffinity="0"/>
                    <body name="r_wrist_roll_link">
                      <joint name="r_wrist_roll_joint" axis="1 0 0" limited="false"/>
                      <geom name="r_palm" type="box" size="0.05 0.04 0.025" pos="0.07 0 0" mass="0.6"/>
                      <site name="r_gripper_tool_frame" pos="0.18 0 0"/>
                      <body name="r_gripper_l_finger_link" pos="0.15 0 0">
                        <joint name="r_gripper_l_finger_joint" type="slide" axis="0 1 0" range="0 0.045"
                               limited="true" damping="20" armature="0.01"/>
                        <geom name="r_gripper_l_finger_pad" type="box" size="0.03 0.005 0.012" pos="0.03 0.005 0"
                              mass="0.05" priority="1" condim="4"/>
                      </body>
                      <body name="r_gripper_r_finger_link" pos="0.15 0 0">
                        <joint name="r_gripper_r_finger_joint" type="slide" axis="0 -1 0" range="0 0.045"
                               limited="true" damping="20" armature="0.01"/>
                        <geom name="r_gripper_r_finger_pad" type="box" size="0.03 0.005 0.012" pos="0.03 -0.005 0"
                              mass="0.05" priority="1" condim="4"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
)";
  xml += world_extra;
  xml += R"(
  </worldbody>
  <tendon>
    <fixed name="r_gripper_opening">
      <joint joint="r_gripper_l_finger_joint" coef="1"/>
      <joint joint="r_gripper_r_finger_joint" coef="1"/>
    </fixed>
  </tendon>
  <equality>
    <joint joint1="r_gripper_l_finger_joint" joint2="r_gripper_r_finger_joint"/>
  </equality>
  <actuator>
    <position name="torso_lift_joint" joint="torso_lift_joint" kp="100000"/>
    <position name="r_shoulder_pan_joint" joint="r_shoulder_pan_joint" kp="1500"/>
    <position name="r_shoulder_lift_joint" joint="r_shoulder_lift_joint" kp="1500"/>
    <position name="r_upper_arm_roll_joint" joint="r_upper_arm_roll_joint" kp="800"/>
    <position name="r_elbow_flex_joint" joint="r_elbow_flex_joint" kp="800"/>
    <position name="r_forearm_roll_joint" joint="r_forearm_roll_joint" kp="300"/>
    <position name="r_wrist_flex_joint" joint="r_wrist_flex_joint" kp="300"/>
    <position name="r_wrist_roll_joint" joint="r_wrist_roll_joint" kp="300"/>
    <position name="r_gripper" tendon="r_gripper_opening" kp="2000" ctrlrange="0 0.09" ctrllimited="true"/>
  </actuator>
</mujoco>
)";
  return xml;
}

}  // namespace roboflow::control::fixtures
