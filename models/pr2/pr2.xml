<!--
  Simulated Willow Garage PR2, primitive geoms, for MuJoCo 2.2.2.

  Built by hand from the PR2 fact table (models/pr2/pr2_kinematics.yaml, a copy
  of the project's reference data): every joint origin, axis and range, every
  mass/COM/inertia comes from it; rigidly attached links are merged into their
  moving neighbour (see docs/model.md for the merge table and every name).

  ROBOT ONLY: no floor, no lights, no keyframes (a keyframe fixes nq, which a
  composed scene changes). A scene includes it with <include file="pr2.xml"/>
  (from disk or from MuJoCo's in-memory VFS); models/pr2/pr2_scene.xml is the
  minimal such scene.

  Collision bits (contype/conaffinity), shared with whoever composes a scene:
    bit 0 (1) world and objects: use contype="1" conaffinity="1" (the default)
    bit 1 (2) robot trunk: base, torso, head, shoulder housings
    bit 2 (4) right arm, bit 3 (8) left arm
  The trunk never collides with itself, an arm never with itself, the arms
  collide with each other and with the trunk (minus the exclusions at the end
  of this file), everything robot collides with bit-0 geoms.
  All robot geoms are in geom group 2, so a renderer or a mj_ray laser can
  leave the robot out with the geomgroup mask.
-->
<mujoco model="pr2">
  <compiler angle="radian" autolimits="true"/>

  <!-- Elliptic cones + impratio 10 make friction hold. noslip is off: with
       the stiff pads (class pr2_pad) a held block, cup or bottle creeps by
       0.001-0.007 mm in 5 s without it, while noslip_iterations="3" costs
       1.3-2.6x in step time whenever objects are in contact (docs/model.md). -->
  <option timestep="0.002" cone="elliptic" impratio="10" noslip_iterations="0"/>

  <!-- Sized for a busy tabletop: 24 objects on a table (blocks and footed
       bottles 4 contacts each, paper cups ~30 on their wall edges) with both
       grippers closed on blocks peaks at 364 contacts / 1126 rows
       (tests/model: BusyTableFitsTheContactBuffers); this leaves 2x room.
       njmax counts rows: 3 per elliptic condim-3 contact, 4 per pad contact.
       Memory per mjData is about 12 njmax^2 bytes (70 MB here) + 8 nstack;
       a composer may override with a later <size> sized to its scene.
       nstack is set because the default (derived from njmax) would be
       280 MB; the Newton solver needs a small fraction of it. -->
  <size nconmax="800" njmax="2400" nstack="4000000"/>

  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="2048"/>
    <!-- near clip = znear * extent: about 1-4 cm for robot-sized scenes, below
         the Kinect's useful range, and fine depth resolution at table range. -->
    <map znear="0.01" zfar="50"/>
  </visual>

  <default>
    <default class="pr2">
      <joint armature="0.02" damping="1"/>
      <geom group="2" contype="2" conaffinity="1" condim="3" friction="1 0.005 0.0001" material="pr2_white"/>
      <site group="2" rgba="1 0.3 0.3 0.5" size="0.005"/>
      <default class="pr2_trunk">
        <geom contype="2" conaffinity="1"/>
      </default>
      <default class="pr2_r_arm">
        <geom contype="4" conaffinity="11"/>
      </default>
      <default class="pr2_l_arm">
        <geom contype="8" conaffinity="7"/>
      </default>
      <!-- Decoration only (casters): no contacts, no mass (bodies carry
           explicit inertials). -->
      <default class="pr2_visual">
        <geom contype="0" conaffinity="0" material="pr2_dark"/>
      </default>
      <!-- Fingertip pads: stiff rubber. priority makes their friction, condim,
           solref and solimp win over the object's in every pad contact;
           condim 4 adds torsional friction so a held object cannot spin about
           the closing axis; solimp close to 1 makes the contact nearly hard,
           which is what stops the creep of a held object (0.95/0.99: 0.04 mm,
           0.999/0.9999: 0.001 mm per 5 s for a 80 g block). -->
      <default class="pr2_pad">
        <geom type="box" size="0.016 0.003 0.0045" priority="1" condim="4" friction="1 0.01 0.0001"
              solref="0.004 1" solimp="0.999 0.9999 0.001" material="pr2_pad"/>
      </default>
      <!-- Finger damping stays low: MuJoCo 2.2 integrates joint damping
           implicitly after the contact solve, so damping that is large for a
           0.2 kg finger (h*d ~ m) softens the pad contacts and held objects
           slip (measured: d = 5..40 no effect, 100: 0.8 mm, 200: 15 mm).
           The servo closes fast; a controller that wants the URDF's
           0.2 m/s gap speed ramps ctrl. -->
      <default class="pr2_finger">
        <joint type="slide" range="0 0.045" damping="40" armature="0.01"/>
        <geom type="box" material="pr2_dark"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="pr2_white" rgba="0.85 0.85 0.85 1"/>
    <material name="pr2_gray" rgba="0.55 0.55 0.57 1"/>
    <material name="pr2_dark" rgba="0.18 0.18 0.2 1"/>
    <material name="pr2_red" rgba="0.65 0.12 0.1 1"/>
    <material name="pr2_pad" rgba="0.05 0.05 0.05 1"/>
  </asset>

  <worldbody>
    <!-- base_footprint: on the floor under base_link; the planar x/y/yaw base.
         Slides first, hinge last, so base_x/base_y are WORLD-frame
         translations and qpos[0..2] is the base pose (x, y, yaw). -->
    <body name="base_footprint" childclass="pr2">
      <joint name="base_x" type="slide" axis="1 0 0" armature="0" damping="0"/>
      <joint name="base_y" type="slide" axis="0 1 0" armature="0" damping="0"/>
      <joint name="base_yaw" type="hinge" axis="0 0 1" armature="0" damping="0"/>
      <site name="base_footprint" pos="0 0 0"/>

      <body name="base_link" pos="0 0 0.051">
        <!-- base_link + 4 caster hubs + 8 wheels (cylinder inertia) + bellow box -->
        <inertial mass="134.415" pos="-0.0548003 0 0.143269"
                  fullinertia="7.12039 7.24587 5.62469 -0.0125669 1.50931 -0.00739668"/>
        <geom name="base_shell" class="pr2_trunk" type="box" size="0.334 0.334 0.115" pos="0 0 0.115" material="pr2_gray"/>
        <geom name="base_rear_upright" class="pr2_trunk" type="box" size="0.0415 0.218 0.213" pos="-0.294 0 0.443" material="pr2_gray"/>
        <geom name="base_bellow" class="pr2_trunk" type="box" size="0.025 0.185 0.15" pos="-0.29 0 0.8" material="pr2_dark"/>
        <!-- Casters are decoration: the base rides on its joints, wheels
             touching the floor would only fight the slides. -->
        <geom class="pr2_visual" type="cylinder" size="0.07 0.04" pos="0.2246 0.2246 0.068"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="0.2246 0.2736 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="0.2246 0.1756 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.07 0.04" pos="0.2246 -0.2246 0.068"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="0.2246 -0.1756 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="0.2246 -0.2736 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.07 0.04" pos="-0.2246 0.2246 0.068"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="-0.2246 0.2736 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="-0.2246 0.1756 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.07 0.04" pos="-0.2246 -0.2246 0.068"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="-0.2246 -0.1756 0.0282" zaxis="0 1 0"/>
        <geom class="pr2_visual" type="cylinder" size="0.074792 0.017" pos="-0.2246 -0.2736 0.0282" zaxis="0 1 0"/>
        <!-- Hokuyo UTM-30LX scan origin (base_laser_link), x forward. -->
        <site name="base_laser" pos="0.275 0 0.252"/>

        <body name="torso_lift_link" pos="-0.05 0 0.739675">
          <joint name="torso_lift_joint" type="slide" axis="0 0 1" range="0 0.33" damping="20000" armature="0"/>
          <!-- torso_lift_link + both side plates + tilting laser mount -->
          <inertial mass="37.039" pos="-0.0960151 0 -0.082148"
                    fullinertia="2.85037 2.60711 0.563235 0.00411633 -0.20363 0.0294013"/>
          <!-- The spine behind and between the shoulder housings; narrower
               than the mesh box, which also wraps the shoulder carriage that
               the shoulder_pan housings model here. -->
          <geom name="torso_spine" class="pr2_trunk" type="box" size="0.15 0.135 0.41" pos="-0.138 0 -0.096"/>
          <geom name="torso_laser_tilt" class="pr2_trunk" type="box" size="0.06 0.08 0.06" pos="0.099 0 0.227" material="pr2_dark"/>

          <body name="head_pan_link" pos="-0.01707 0 0.38145">
            <joint name="head_pan_joint" type="hinge" axis="0 0 1" range="-3.007 3.007" damping="3" armature="0.01"/>
            <inertial mass="6.339" pos="0.010907 0.031693 0.090507"
                      fullinertia="0.0324976 0.0465456 0.0576527 0.000636041 0.00258515 -0.00245343"/>
            <geom name="head_pan" class="pr2_trunk" type="box" size="0.129 0.16 0.0725" pos="0.016 0 0.007" material="pr2_gray"/>

            <body name="head_tilt_link" pos="0.068 0 0">
              <joint name="head_tilt_joint" type="hinge" axis="0 1 0" range="-0.471238 1.39626" damping="5" armature="0.01"/>
              <!-- head_tilt_link + sensor plate/mount/stereo frames + Kinect mount, IR, RGB, Prosilica links -->
              <inertial mass="5.039" pos="-0.00905361 -0.0172338 0.0704617"
                        fullinertia="0.0391386 0.0772906 0.0755149 0.00168521 0.0103403 0.00133618"/>
              <geom name="head_tilt" class="pr2_trunk" type="box" size="0.1305 0.148 0.1085" pos="-0.053 0 0.047"/>
              <!-- Swept-back Kinect mount: post and sensor bar, both behind the
                   RGB camera so the camera never sees them. -->
              <geom name="kinect_post" class="pr2_trunk" type="box" size="0.02 0.03 0.058" pos="-0.185 0 0.213" material="pr2_dark"/>
              <geom name="kinect_bar" class="pr2_trunk" type="box" size="0.022 0.14 0.02" pos="-0.175 0 0.289" material="pr2_dark"/>
              <!-- Kinect1 RGB camera (head_mount_kinect_rgb_link), 640x480,
                   57 deg horizontal FOV: fovy = 2 atan(tan(28.5 deg) 480/640). -->
              <camera name="head_camera" pos="-0.147067 -0.0175 0.291953" xyaxes="0 -1 0 0 0 1" fovy="44.314"/>
              <site name="head_camera" pos="-0.147067 -0.0175 0.291953" xyaxes="0 -1 0 0 0 1"/>
            </body>
          </body>

          <!-- ===================== right arm ===================== -->
          <body name="r_shoulder_pan_link" pos="0 -0.188 0">
            <joint name="r_shoulder_pan_joint" type="hinge" axis="0 0 1" range="-2.2853981634 0.714601836603"
                   damping="60" armature="0.2"/>
            <inertial mass="25.799322" pos="-0.001201 0.024513 -0.098231"
                      fullinertia="0.86617914248 0.87421714893 0.27353821674 -0.06086507933 -0.12118061183 -0.05886609911"/>
            <geom name="r_shoulder_housing" class="pr2_trunk" type="cylinder" size="0.127 0.3165" pos="0 0 -0.1745"/>
            <geom name="r_shoulder_yoke" class="pr2_trunk" type="box" size="0.05 0.1 0.125" pos="0.18 0 0" material="pr2_gray"/>
            <body name="r_shoulder_lift_link" pos="0.1 0 0">
              <joint name="r_shoulder_lift_joint" type="hinge" axis="0 1 0" range="-0.5236 1.3963" damping="40" armature="0.2"/>
              <inertial mass="2.74988" pos="0.02195 -0.02664 -0.03127"
                        fullinertia="0.02105584615 0.02127223737 0.01975753814 0.00496704022 -0.00194808955 0.0011042549"/>
              <geom name="r_shoulder_lift" class="pr2_r_arm" type="cylinder" size="0.125 0.0765" zaxis="0 1 0" material="pr2_gray"/>
              <body name="r_upper_arm_roll_link">
                <joint name="r_upper_arm_roll_joint" type="hinge" axis="1 0 0" range="-3.9 0.8" damping="8" armature="0.05"/>
                <body name="r_upper_arm_link">
                  <!-- upper_arm_link + the 0.1 kg upper_arm_roll_link -->
                  <inertial mass="6.11769" pos="0.210482 -0.015945 -0.000196731"
                            fullinertia="0.0154033 0.0792406 0.0806174 0.0040983 -0.000704319 -0.000179683"/>
                  <geom name="r_upper_arm" class="pr2_r_arm" type="capsule" fromto="0.05 0 0 0.36 0 0" size="0.08"/>
                  <body name="r_elbow_flex_link" pos="0.4 0 0">
                    <joint name="r_elbow_flex_joint" type="hinge" axis="0 1 0" range="-2.3213 0" damping="15" armature="0.05"/>
                    <inertial mass="1.90327" pos="0.01014 0.00032 -0.01211"
                              fullinertia="0.00346541989 0.00441606455 0.00359156824 4.066825e-05 0.00043171614 -3.968914e-05"/>
                    <geom name="r_elbow_flex" class="pr2_r_arm" type="cylinder" size="0.08 0.0465" pos="0.006 0 0" zaxis="0 1 0" material="pr2_gray"/>
                    <body name="r_forearm_roll_link">
                      <joint name="r_forearm_roll_joint" type="hinge" axis="1 0 0" limited="false" damping="4" armature="0.02"/>
                      <body name="r_forearm_link">
                        <!-- forearm_link + the 0.1 kg forearm_roll_link + forearm camera frame -->
                        <inertial mass="2.68968" pos="0.180727 -0.000163048 -0.00858343"
                                  fullinertia="0.00368434 0.0185334 0.0200133 5.53089e-05 0.000904462 -1.3343e-05"/>
                        <geom name="r_forearm_roll" class="pr2_r_arm" type="cylinder" fromto="-0.025 0 0 0.107 0 0" size="0.041" material="pr2_gray"/>
                        <geom name="r_forearm" class="pr2_r_arm" type="capsule" fromto="0.12 0 0.006 0.30 0 0.006" size="0.06"/>
                        <body name="r_wrist_flex_link" pos="0.321 0 0">
                          <joint name="r_wrist_flex_joint" type="hinge" axis="0 1 0" range="-2.18 0" damping="3" armature="0.02"/>
                          <inertial mass="0.61402" pos="-0.00157 0 -0.00075"
                                    fullinertia="0.00065165722 0.00019824443 0.00064450498 2.8864e-07 3.03477e-06 -2.2645e-07"/>
                          <geom name="r_wrist_flex" class="pr2_r_arm" type="box" size="0.0325 0.0215 0.039" pos="-0.005 0 -0.0015" material="pr2_gray"/>
                          <body name="r_wrist_roll_link">
                            <joint name="r_wrist_roll_joint" type="hinge" axis="1 0 0" limited="false" damping="3" armature="0.02"/>
                            <body name="r_gripper_palm_link">
                              <!-- gripper_palm_link + the 0.1 kg wrist_roll_link + accelerometer, motor slider and screw links -->
                              <inertial mass="0.70107" pos="0.0595998 0.000438526 -0.000984614"
                                        fullinertia="0.000352409 0.00129805 0.00148615 -1.78431e-05 3.65921e-06 -5.32397e-07"/>
                              <geom name="r_wrist_roll" class="pr2_r_arm" type="cylinder" fromto="0.025 0 0 0.042 0 0" size="0.019" material="pr2_dark"/>
                              <geom name="r_gripper_palm" class="pr2_r_arm" type="box" size="0.048 0.0505 0.02425" pos="0.0774 0 0" material="pr2_red"/>
                              <site name="r_gripper_tool_frame" pos="0.18 0 0"/>
                              <!-- Fingers: mirrored slides, 0 = pads touching, 0.045 each = 0.09 gap. -->
                              <body name="r_gripper_l_finger_link" childclass="pr2_finger">
                                <joint name="r_gripper_l_finger_joint" axis="0 1 0"/>
                                <inertial mass="0.21545" pos="0.125118 0.0253494 -0.00130363"
                                          fullinertia="8.92038e-05 0.000331906 0.000324507 2.72434e-05 -1.32684e-05 -2.5134e-06"/>
                                <geom name="r_gripper_l_finger" class="pr2_r_arm" type="box" size="0.04 0.01 0.012" pos="0.115 0.04 0" material="pr2_dark"/>
                                <geom name="r_gripper_l_finger_tip" class="pr2_r_arm" type="box" size="0.026 0.013 0.011" pos="0.176 0.019 0" material="pr2_dark"/>
                                <geom name="r_gripper_l_pad_upper" class="pr2_pad" contype="4" conaffinity="11" pos="0.18 0.003 0.0055"/>
                                <geom name="r_gripper_l_pad_lower" class="pr2_pad" contype="4" conaffinity="11" pos="0.18 0.003 -0.0055"/>
                                <site name="r_gripper_l_pad" type="box" size="0.017 0.004 0.0105" pos="0.18 0.003 0"/>
                              </body>
                              <body name="r_gripper_r_finger_link" childclass="pr2_finger">
                                <joint name="r_gripper_r_finger_joint" axis="0 -1 0"/>
                                <inertial mass="0.21808" pos="0.124796 -0.0254208 -0.0007575"
                                          fullinertia="8.90134e-05 0.000334549 0.000325887 -2.81078e-05 -1.03654e-05 2.14075e-06"/>
                                <geom name="r_gripper_r_finger" class="pr2_r_arm" type="box" size="0.04 0.01 0.012" pos="0.115 -0.04 0" material="pr2_dark"/>
                                <geom name="r_gripper_r_finger_tip" class="pr2_r_arm" type="box" size="0.026 0.013 0.011" pos="0.176 -0.019 0" material="pr2_dark"/>
                                <geom name="r_gripper_r_pad_upper" class="pr2_pad" contype="4" conaffinity="11" pos="0.18 -0.003 0.0055"/>
                                <geom name="r_gripper_r_pad_lower" class="pr2_pad" contype="4" conaffinity="11" pos="0.18 -0.003 -0.0055"/>
                                <site name="r_gripper_r_pad" type="box" size="0.017 0.004 0.0105" pos="0.18 -0.003 0"/>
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
          </body>

          <!-- ===================== left arm ===================== -->
          <body name="l_shoulder_pan_link" pos="0 0.188 0">
            <joint name="l_shoulder_pan_joint" type="hinge" axis="0 0 1" range="-0.714601836603 2.2853981634"
                   damping="60" armature="0.2"/>
            <inertial mass="25.799322" pos="-0.001201 0.024513 -0.098231"
                      fullinertia="0.86617914248 0.87421714893 0.27353821674 -0.06086507933 -0.12118061183 -0.05886609911"/>
            <geom name="l_shoulder_housing" class="pr2_trunk" type="cylinder" size="0.127 0.3165" pos="0 0 -0.1745"/>
            <geom name="l_shoulder_yoke" class="pr2_trunk" type="box" size="0.05 0.1 0.125" pos="0.18 0 0" material="pr2_gray"/>
            <body name="l_shoulder_lift_link" pos="0.1 0 0">
              <joint name="l_shoulder_lift_joint" type="hinge" axis="0 1 0" range="-0.5236 1.3963" damping="40" armature="0.2"/>
              <inertial mass="2.74988" pos="0.02195 -0.02664 -0.03127"
                        fullinertia="0.02105584615 0.02127223737 0.01975753814 0.00496704022 -0.00194808955 0.0011042549"/>
              <geom name="l_shoulder_lift" class="pr2_l_arm" type="cylinder" size="0.125 0.0765" zaxis="0 1 0" material="pr2_gray"/>
              <body name="l_upper_arm_roll_link">
                <joint name="l_upper_arm_roll_joint" type="hinge" axis="1 0 0" range="-0.8 3.9" damping="8" armature="0.05"/>
                <body name="l_upper_arm_link">
                  <!-- upper_arm_link + the 0.1 kg upper_arm_roll_link -->
                  <inertial mass="6.11769" pos="0.210551 0.016309 -0.000560683"
                            fullinertia="0.0153331 0.0792438 0.0805498 -0.00374234 0.000619656 -0.000198608"/>
                  <geom name="l_upper_arm" class="pr2_l_arm" type="capsule" fromto="0.05 0 0 0.36 0 0" size="0.08"/>
                  <body name="l_elbow_flex_link" pos="0.4 0 0">
                    <joint name="l_elbow_flex_joint" type="hinge" axis="0 1 0" range="-2.3213 0" damping="15" armature="0.05"/>
                    <inertial mass="1.90327" pos="0.01014 0.00032 -0.01211"
                              fullinertia="0.00346541989 0.00441606455 0.00359156824 4.066825e-05 0.00043171614 -3.968914e-05"/>
                    <geom name="l_elbow_flex" class="pr2_l_arm" type="cylinder" size="0.08 0.0465" pos="0.006 0 0" zaxis="0 1 0" material="pr2_gray"/>
                    <body name="l_forearm_roll_link">
                      <joint name="l_forearm_roll_joint" type="hinge" axis="1 0 0" limited="false" damping="4" armature="0.02"/>
                      <body name="l_forearm_link">
                        <!-- forearm_link + the 0.1 kg forearm_roll_link + forearm camera frame -->
                        <inertial mass="2.68968" pos="0.180727 -0.000163048 -0.00858343"
                                  fullinertia="0.00368434 0.0185334 0.0200133 5.53089e-05 0.000904462 -1.3343e-05"/>
                        <geom name="l_forearm_roll" class="pr2_l_arm" type="cylinder" fromto="-0.025 0 0 0.107 0 0" size="0.041" material="pr2_gray"/>
                        <geom name="l_forearm" class="pr2_l_arm" type="capsule" fromto="0.12 0 0.006 0.30 0 0.006" size="0.06"/>
                        <body name="l_wrist_flex_link" pos="0.321 0 0">
                          <joint name="l_wrist_flex_joint" type="hinge" axis="0 1 0" range="-2.18 0" damping="3" armature="0.02"/>
                          <inertial mass="0.61402" pos="-0.00157 0 -0.00075"
                                    fullinertia="0.00065165722 0.00019824443 0.00064450498 2.8864e-07 3.03477e-06 -2.2645e-07"/>
                          <geom name="l_wrist_flex" class="pr2_l_arm" type="box" size="0.0325 0.0215 0.039" pos="-0.005 0 -0.0015" material="pr2_gray"/>
                          <body name="l_wrist_roll_link">
                            <joint name="l_wrist_roll_joint" type="hinge" axis="1 0 0" limited="false" damping="3" armature="0.02"/>
                            <body name="l_gripper_palm_link">
                              <!-- gripper_palm_link + the 0.1 kg wrist_roll_link + accelerometer, motor slider and screw links -->
                              <inertial mass="0.70107" pos="0.0595998 0.000438526 -0.000984614"
                                        fullinertia="0.000352409 0.00129805 0.00148615 -1.78431e-05 3.65921e-06 -5.32397e-07"/>
                              <geom name="l_wrist_roll" class="pr2_l_arm" type="cylinder" fromto="0.025 0 0 0.042 0 0" size="0.019" material="pr2_dark"/>
                              <geom name="l_gripper_palm" class="pr2_l_arm" type="box" size="0.048 0.0505 0.02425" pos="0.0774 0 0" material="pr2_red"/>
                              <site name="l_gripper_tool_frame" pos="0.18 0 0"/>
                              <body name="l_gripper_l_finger_link" childclass="pr2_finger">
                                <joint name="l_gripper_l_finger_joint" axis="0 1 0"/>
                                <inertial mass="0.21545" pos="0.125118 0.0253494 -0.00130363"
                                          fullinertia="8.92038e-05 0.000331906 0.000324507 2.72434e-05 -1.32684e-05 -2.5134e-06"/>
                                <geom name="l_gripper_l_finger" class="pr2_l_arm" type="box" size="0.04 0.01 0.012" pos="0.115 0.04 0" material="pr2_dark"/>
                                <geom name="l_gripper_l_finger_tip" class="pr2_l_arm" type="box" size="0.026 0.013 0.011" pos="0.176 0.019 0" material="pr2_dark"/>
                                <geom name="l_gripper_l_pad_upper" class="pr2_pad" contype="8" conaffinity="7" pos="0.18 0.003 0.0055"/>
                                <geom name="l_gripper_l_pad_lower" class="pr2_pad" contype="8" conaffinity="7" pos="0.18 0.003 -0.0055"/>
                                <site name="l_gripper_l_pad" type="box" size="0.017 0.004 0.0105" pos="0.18 0.003 0"/>
                              </body>
                              <body name="l_gripper_r_finger_link" childclass="pr2_finger">
                                <joint name="l_gripper_r_finger_joint" axis="0 -1 0"/>
                                <inertial mass="0.21808" pos="0.124796 -0.0254208 -0.0007575"
                                          fullinertia="8.90134e-05 0.000334549 0.000325887 -2.81078e-05 -1.03654e-05 2.14075e-06"/>
                                <geom name="l_gripper_r_finger" class="pr2_l_arm" type="box" size="0.04 0.01 0.012" pos="0.115 -0.04 0" material="pr2_dark"/>
                                <geom name="l_gripper_r_finger_tip" class="pr2_l_arm" type="box" size="0.026 0.013 0.011" pos="0.176 -0.019 0" material="pr2_dark"/>
                                <geom name="l_gripper_r_pad_upper" class="pr2_pad" contype="8" conaffinity="7" pos="0.18 -0.003 0.0055"/>
                                <geom name="l_gripper_r_pad_lower" class="pr2_pad" contype="8" conaffinity="7" pos="0.18 -0.003 -0.0055"/>
                                <site name="l_gripper_r_pad" type="box" size="0.017 0.004 0.0105" pos="0.18 -0.003 0"/>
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
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Pairs whose primitive stand-ins overlap although the real links clear
       each other (the housings, spine and upper arms are boxes/cylinders
       around curved meshes). Parent-child pairs are filtered by MuJoCo
       already; the robot has no world-welded body (the base moves on its
       joints), so no world pair is needed. -->
  <contact>
    <exclude body1="torso_lift_link" body2="r_shoulder_lift_link"/>
    <exclude body1="torso_lift_link" body2="r_upper_arm_link"/>
    <exclude body1="r_shoulder_pan_link" body2="r_upper_arm_link"/>
    <exclude body1="r_shoulder_pan_link" body2="r_elbow_flex_link"/>
    <exclude body1="torso_lift_link" body2="l_shoulder_lift_link"/>
    <exclude body1="torso_lift_link" body2="l_upper_arm_link"/>
    <exclude body1="l_shoulder_pan_link" body2="l_upper_arm_link"/>
    <exclude body1="l_shoulder_pan_link" body2="l_elbow_flex_link"/>
    <!-- The S8 tucked pose nests the folded arms closer than the capsules
         allow: these arm-arm pairs touch there and are left out. -->
    <exclude body1="r_upper_arm_link" body2="l_forearm_link"/>
    <exclude body1="r_upper_arm_link" body2="l_gripper_palm_link"/>
    <exclude body1="r_upper_arm_link" body2="l_gripper_r_finger_link"/>
    <exclude body1="r_elbow_flex_link" body2="l_forearm_link"/>
    <exclude body1="r_forearm_link" body2="l_forearm_link"/>
    <exclude body1="r_forearm_link" body2="l_wrist_flex_link"/>
    <exclude body1="r_wrist_flex_link" body2="l_upper_arm_link"/>
  </contact>

  <tendon>
    <!-- Fingertip gap (m): the sum of both finger openings. -->
    <fixed name="r_gripper_gap">
      <joint joint="r_gripper_l_finger_joint" coef="1"/>
      <joint joint="r_gripper_r_finger_joint" coef="1"/>
    </fixed>
    <fixed name="l_gripper_gap">
      <joint joint="l_gripper_l_finger_joint" coef="1"/>
      <joint joint="l_gripper_r_finger_joint" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <!-- Couples the two fingers of a hand (the real gripper's linkage); it
         never touches a grasped object. -->
    <joint name="r_gripper_coupling" joint1="r_gripper_r_finger_joint" joint2="r_gripper_l_finger_joint"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
    <joint name="l_gripper_coupling" joint1="l_gripper_r_finger_joint" joint2="l_gripper_l_finger_joint"
           polycoef="0 1 0 0 0" solref="0.005 1"/>
  </equality>

  <actuator>
    <!-- Base: world-frame velocity servos; ctrl = desired velocity, clamped by
         ctrlrange to the S7 limits; forcerange bounds the push on obstacles
         (and the acceleration to about 2.3 m/s^2 / 3 rad/s^2). -->
    <velocity name="base_x" joint="base_x" kv="5000" ctrlrange="-1 1" forcerange="-600 600"/>
    <velocity name="base_y" joint="base_y" kv="5000" ctrlrange="-1 1" forcerange="-600 600"/>
    <velocity name="base_yaw" joint="base_yaw" kv="1000" ctrlrange="-2 2" forcerange="-60 60"/>

    <position name="torso_lift_joint" joint="torso_lift_joint" kp="100000" ctrlrange="0 0.33" forcerange="-10000 10000"/>
    <position name="head_pan_joint" joint="head_pan_joint" kp="30" ctrlrange="-3.007 3.007" forcerange="-2.645 2.645"/>
    <position name="head_tilt_joint" joint="head_tilt_joint" kp="100" ctrlrange="-0.471238 1.39626" forcerange="-18 18"/>

    <position name="r_shoulder_pan_joint" joint="r_shoulder_pan_joint" kp="2400" ctrlrange="-2.2853981634 0.714601836603" forcerange="-30 30"/>
    <position name="r_shoulder_lift_joint" joint="r_shoulder_lift_joint" kp="1200" ctrlrange="-0.5236 1.3963" forcerange="-30 30"/>
    <position name="r_upper_arm_roll_joint" joint="r_upper_arm_roll_joint" kp="1000" ctrlrange="-3.9 0.8" forcerange="-30 30"/>
    <position name="r_elbow_flex_joint" joint="r_elbow_flex_joint" kp="700" ctrlrange="-2.3213 0" forcerange="-30 30"/>
    <position name="r_forearm_roll_joint" joint="r_forearm_roll_joint" kp="300" ctrllimited="false" forcerange="-30 30"/>
    <position name="r_wrist_flex_joint" joint="r_wrist_flex_joint" kp="300" ctrlrange="-2.18 0" forcerange="-10 10"/>
    <position name="r_wrist_roll_joint" joint="r_wrist_roll_joint" kp="300" ctrllimited="false" forcerange="-10 10"/>
    <!-- ctrl = commanded fingertip gap (m): 0 squeezes with the full force. -->
    <position name="r_gripper" tendon="r_gripper_gap" kp="10000" ctrlrange="0 0.09" forcerange="-40 40"/>

    <position name="l_shoulder_pan_joint" joint="l_shoulder_pan_joint" kp="2400" ctrlrange="-0.714601836603 2.2853981634" forcerange="-30 30"/>
    <position name="l_shoulder_lift_joint" joint="l_shoulder_lift_joint" kp="1200" ctrlrange="-0.5236 1.3963" forcerange="-30 30"/>
    <position name="l_upper_arm_roll_joint" joint="l_upper_arm_roll_joint" kp="1000" ctrlrange="-0.8 3.9" forcerange="-30 30"/>
    <position name="l_elbow_flex_joint" joint="l_elbow_flex_joint" kp="700" ctrlrange="-2.3213 0" forcerange="-30 30"/>
    <position name="l_forearm_roll_joint" joint="l_forearm_roll_joint" kp="300" ctrllimited="false" forcerange="-30 30"/>
    <position name="l_wrist_flex_joint" joint="l_wrist_flex_joint" kp="300" ctrlrange="-2.18 0" forcerange="-10 10"/>
    <position name="l_wrist_roll_joint" joint="l_wrist_roll_joint" kp="300" ctrllimited="false" forcerange="-10 10"/>
    <position name="l_gripper" tendon="l_gripper_gap" kp="10000" ctrlrange="0 0.09" forcerange="-40 40"/>
  </actuator>

  <sensor>
    <tendonpos name="r_gripper_gap" tendon="r_gripper_gap"/>
    <tendonpos name="l_gripper_gap" tendon="l_gripper_gap"/>
    <actuatorfrc name="r_gripper_force" actuator="r_gripper"/>
    <actuatorfrc name="l_gripper_force" actuator="l_gripper"/>
    <touch name="r_gripper_l_pad" site="r_gripper_l_pad"/>
    <touch name="r_gripper_r_pad" site="r_gripper_r_pad"/>
    <touch name="l_gripper_l_pad" site="l_gripper_l_pad"/>
    <touch name="l_gripper_r_pad" site="l_gripper_r_pad"/>
  </sensor>
</mujoco>
