<!-- Franka Kitchen as D4RL's kitchen-*-v0 sets it up, written for hmd_ros from the published facts
     (docs/kitchen.md): the Panda of D4RL's chain0.xml (link offsets, joint axes and ranges, masses,
     damping, position actuators) with collision from capsules and boxes, and the kitchen's
     articulated objects at their world poses with their joint ranges and couplings. D4RL's meshes
     are not available here, so furniture is drawn and collides as boxes and cylinders around the
     same joints; the handles, knobs, lever and kettle keep their published sizes and places.
     Joint order = D4RL's qpos order: 9 robot joints, then the 21 object coordinates. -->
<mujoco model="kitchen">
  <compiler angle="radian"/>
  <option timestep="0.002" cone="elliptic" impratio="10"/>
  <size njmax="1000" nconmax="200"/>
  <default>
    <!-- Robot geoms collide with furniture and the kettle, never with each other. -->
    <default class="panda">
      <joint limited="true" damping="100"/>
      <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001" rgba="0.92 0.92 0.95 1"/>
      <default class="panda_forearm">
        <joint damping="10"/>
      </default>
      <default class="panda_finger">
        <joint type="slide" range="0 0.04" damping="100" armature="5"/>
        <geom condim="4" friction="1.5 0.01 0.001" rgba="0.3 0.3 0.3 1"/>
      </default>
    </default>
    <!-- Furniture: touched by the robot and the kettle, never by itself. -->
    <default class="furniture">
      <joint limited="true" damping="2" frictionloss="2" armature="0.01"/>
      <geom contype="0" conaffinity="1" condim="3" rgba="0.75 0.7 0.62 1"/>
      <default class="handle">
        <geom rgba="0.55 0.55 0.6 1"/>
      </default>
      <default class="oven">
        <joint damping="2" frictionloss="0" armature="0.001"/>
        <geom rgba="0.25 0.25 0.28 1"/>
      </default>
    </default>
    <default class="kettle">
      <geom contype="1" conaffinity="1" condim="4" solimp=".8 .9 .01" solref=".02 1"
            friction="1 0.005 0.0001" rgba="0.85 0.85 0.88 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="4 4 0.1" class="furniture" rgba="0.8 0.8 0.78 1"/>

    <!-- The Panda: base at (0, 0, 1.8), its x axis along world +y; every joint a hinge about its
         body's z axis (D4RL chain0.xml). -->
    <body name="panda0_link0" pos="0 0 1.8" euler="0 0 1.57" childclass="panda">
      <inertial pos="-0.04 0 0.06" mass="2.91242" diaginertia="0.012 0.012 0.01"/>
      <geom name="pedestal" type="cylinder" size="0.12 0.9" pos="-0.04 0 -0.9" contype="0"
            conaffinity="0" rgba="0.4 0.4 0.42 1"/>
      <geom name="link0_col" type="capsule" fromto="-0.05 0 0.03 0 0 0.14" size="0.08"/>
      <body name="panda0_link1" pos="0 0 0.333">
        <inertial pos="0 -0.03 -0.12" mass="2.7063" diaginertia="0.02 0.02 0.006"/>
        <joint name="panda0_joint1" range="-2.8973 2.8973"/>
        <geom name="link1_col" type="capsule" fromto="0 0 -0.19 0 0 -0.03" size="0.065"/>
        <body name="panda0_link2" quat="0.707107 -0.707107 0 0">
          <inertial pos="0 -0.07 0.03" mass="2.73046" diaginertia="0.02 0.006 0.02"/>
          <joint name="panda0_joint2" range="-1.7628 1.7628"/>
          <geom name="link2_col" type="capsule" fromto="0 0 -0.03 0 -0.19 0" size="0.065"/>
          <body name="panda0_link3" pos="0 -0.316 0" quat="0.707107 0.707107 0 0">
            <inertial pos="0.04 0.02 -0.06" mass="2.04104" diaginertia="0.01 0.01 0.005"/>
            <joint name="panda0_joint3" range="-2.8973 2.8973"/>
            <geom name="link3_col" type="capsule" fromto="0 0 -0.14 0 0 -0.02" size="0.06"/>
            <geom name="link3_elbow" type="capsule" fromto="0.02 0 -0.02 0.0825 0 0" size="0.055"/>
            <body name="panda0_link4" pos="0.0825 0 0" quat="0.707107 0.707107 0 0">
              <inertial pos="-0.04 0.05 0.03" mass="2.08129" diaginertia="0.01 0.01 0.005"/>
              <joint name="panda0_joint4" range="-3.0718 -0.4"/>
              <geom name="link4_col" type="capsule" fromto="0 0 0 -0.0825 0.09 0" size="0.055"/>
              <body name="panda0_link5" pos="-0.0825 0.384 0" quat="0.707107 -0.707107 0 0">
                <inertial pos="0 0.04 -0.11" mass="3.00049" diaginertia="0.03 0.03 0.006"/>
                <joint name="panda0_joint5" class="panda_forearm" range="-2.8973 2.8973"/>
                <geom name="link5_col" type="capsule" fromto="0 0 -0.26 0 0 -0.05" size="0.05"/>
                <geom name="link5_wrist" type="capsule" fromto="0 0.08 -0.02 0 0.08 -0.12"
                      size="0.03"/>
                <body name="panda0_link6" euler="1.57 0 1.57">
                  <inertial pos="0.06 0 0" mass="1.3235" diaginertia="0.004 0.004 0.004"/>
                  <joint name="panda0_joint6" class="panda_forearm" range="-1.6573 2.1127"/>
                  <geom name="link6_col" type="capsule" fromto="0 0 -0.02 0.088 0 -0.02"
                        size="0.05"/>
                  <body name="panda0_link7" pos="0.088 0 0" euler="1.57 0 0.7854">
                    <inertial pos="0 0 0.08" mass="0.2" diaginertia="0.0005 0.0005 0.0005"/>
                    <joint name="panda0_joint7" class="panda_forearm" range="-2.8973 2.8973"/>
                    <geom name="link7_col" type="capsule" fromto="0 0 0.0 0 0 0.06" size="0.045"/>
                    <!-- The hand (no joint of its own): 0.107 along the flange, yawed -45 deg. -->
                    <body name="panda0_hand" pos="0 0 0.107" quat="0.92388 0 0 -0.382683">
                      <inertial pos="0 0 0.03" mass="0.81909" diaginertia="0.003 0.0005 0.003"/>
                      <geom name="hand_col" type="box" size="0.025 0.095 0.028" pos="0 0 0.03"/>
                      <site name="end_effector" pos="0 0 0.103" size="0.01" rgba="1 0.2 0.2 1"/>
                      <body name="panda0_leftfinger" pos="0 0 0.0584">
                        <inertial pos="0 0.01 0.025" mass="0.0927059"
                                  diaginertia="3e-5 3e-5 1e-5"/>
                        <joint name="panda0_finger_joint1" class="panda_finger" axis="0 1 0"/>
                        <geom name="leftfinger_pad" class="panda_finger" type="box"
                              size="0.01 0.01 0.026" pos="0 0.01 0.026"/>
                      </body>
                      <body name="panda0_rightfinger" pos="0 0 0.0584">
                        <inertial pos="0 -0.01 0.025" mass="0.0927059"
                                  diaginertia="3e-5 3e-5 1e-5"/>
                        <joint name="panda0_finger_joint2" class="panda_finger" axis="0 -1 0"/>
                        <geom name="rightfinger_pad" class="panda_finger" type="box"
                              size="0.01 0.01 0.026" pos="0 -0.01 0.026"/>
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

    <!-- The kitchen, placed like D4RL's desk body at (-0.1, 0.75, 0); offsets below are in its
         frame. -->
    <body name="desk" pos="-0.1 0.75 0" childclass="furniture">
      <!-- Counter top at z 1.6194, where the kettle rests; the robot stands in front of it. -->
      <geom name="counter" type="box" size="1.0 0.525 0.80971" pos="-0.2 -0.075 0.80971"/>
      <geom name="backwall" type="box" size="1.0 0.05 0.9" pos="-0.2 0.5 2.4"/>

      <!-- Oven: four knobs on the panel above the stove, each coupled to its burner. -->
      <body name="ovenroot" pos="0.115 -0.2921 0.9834">
        <geom name="knob_panel" class="oven" type="box" size="0.15 0.01 0.13"
              pos="-0.2095 0.245 1.3"/>
        <body name="knob1" pos="-0.148 0.22 1.243" euler="1.57 0 0">
          <joint name="knob_Joint_1" class="oven" type="hinge" axis="0 0 1" range="-1.57 0"/>
          <geom name="knob1_grip" class="oven" type="box" size="0.014 0.048 0.018"
                pos="0 0 0.02" rgba="0.7 0.7 0.72 1"/>
          <geom name="knob1_disc" class="oven" type="cylinder" size="0.05 0.004" pos="0 0 0.003"/>
        </body>
        <body name="burner1" pos="0.206 -0.1189 0.6096">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="burner_Joint_1" class="oven" type="slide" axis="0 0 -1" range="-0.009 0"/>
          <geom name="burner1_plate" class="oven" type="cylinder" size="0.1 0.002" pos="0 0 0.028"
                contype="0" conaffinity="0" rgba="0.8 0.2 0.1 1"/>
        </body>
        <body name="knob2" pos="-0.271 0.22 1.243" euler="1.57 0 0">
          <joint name="knob_Joint_2" class="oven" type="hinge" axis="0 0 1" range="-1.57 0"/>
          <geom name="knob2_grip" class="oven" type="box" size="0.014 0.048 0.018"
                pos="0 0 0.02" rgba="0.7 0.7 0.72 1"/>
          <geom name="knob2_disc" class="oven" type="cylinder" size="0.05 0.004" pos="0 0 0.003"/>
        </body>
        <body name="burner2" pos="-0.24 -0.1189 0.6096">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="burner_Joint_2" class="oven" type="slide" axis="0 0 -1" range="-0.009 0"/>
          <geom name="burner2_plate" class="oven" type="cylinder" size="0.1 0.002" pos="0 0 0.028"
                contype="0" conaffinity="0" rgba="0.8 0.2 0.1 1"/>
        </body>
        <body name="knob3" pos="-0.148 0.22 1.357" euler="1.57 0 0">
          <joint name="knob_Joint_3" class="oven" type="hinge" axis="0 0 1" range="-1.57 0"/>
          <geom name="knob3_grip" class="oven" type="box" size="0.014 0.048 0.018"
                pos="0 0 0.02" rgba="0.7 0.7 0.72 1"/>
          <geom name="knob3_disc" class="oven" type="cylinder" size="0.05 0.004" pos="0 0 0.003"/>
        </body>
        <body name="burner3" pos="0.204 0.3221 0.6096">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="burner_Joint_3" class="oven" type="slide" axis="0 0 -1" range="-0.009 0"/>
          <geom name="burner3_plate" class="oven" type="cylinder" size="0.1 0.002" pos="0 0 0.028"
                contype="0" conaffinity="0" rgba="0.8 0.2 0.1 1"/>
        </body>
        <body name="knob4" pos="-0.271 0.22 1.357" euler="1.57 0 0">
          <joint name="knob_Joint_4" class="oven" type="hinge" axis="0 0 1" range="-1.57 0"/>
          <geom name="knob4_grip" class="oven" type="box" size="0.014 0.048 0.018"
                pos="0 0 0.02" rgba="0.7 0.7 0.72 1"/>
          <geom name="knob4_disc" class="oven" type="cylinder" size="0.05 0.004" pos="0 0 0.003"/>
        </body>
        <body name="burner4" pos="-0.237 0.3221 0.6096">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="burner_Joint_4" class="oven" type="slide" axis="0 0 -1" range="-0.009 0"/>
          <geom name="burner4_plate" class="oven" type="cylinder" size="0.1 0.002" pos="0 0 0.028"
                contype="0" conaffinity="0" rgba="0.8 0.2 0.1 1"/>
        </body>
      </body>

      <!-- Hood with the light switch: a lever about a vertical axis, coupled to the light. -->
      <body name="hoodroot" pos="0.1 0.188 2.33">
        <geom name="switch_plate" type="box" size="0.05 0.01 0.05" pos="-0.4 -0.2273 -0.05"/>
        <body name="lightswitchroot" pos="-0.4 -0.2473 -0.05">
          <inertial pos="0.0263 -0.065 0" mass="0.1" diaginertia="1e-4 1e-4 1e-4"/>
          <joint name="lightswitch_joint" type="hinge" axis="0 0 1" range="-0.7 0" damping="0"
                 frictionloss="1" armature="0.001"/>
          <geom name="lightswitch_lever" class="handle" type="capsule" size="0.021 0.03"
                pos="0.0263 -0.065 0" euler="1.57 0 0"/>
        </body>
        <body name="lightblock" pos="-0.4 -0.05 0.05">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="light_joint" type="slide" axis="0 0 -1" range="-0.05 0" damping="0"
                 frictionloss="0"/>
          <geom name="light_bulb" type="box" size="0.2 0.05 0.01" contype="0" conaffinity="0"
                rgba="1 0.95 0.6 1"/>
        </body>
      </body>

      <!-- Slide cabinet: a door sliding along +x. -->
      <body name="slide" pos="0.4 0.3 2.6">
        <geom name="slide_housing" type="box" size="0.45 0.17 0.2" pos="0 -0.2 0"/>
        <body name="slidelink" pos="-0.225 -0.32 0">
          <joint name="slidedoor_joint" type="slide" axis="1 0 0" range="0 0.44"/>
          <geom name="slidedoor_plate" type="box" size="0.225 0.01 0.19" pos="0 -0.07 0"
                mass="0.5"/>
          <geom name="slide_handle" class="handle" type="cylinder" size="0.022 0.159"
                pos="-0.183 -0.123 0"/>
          <geom name="slide_handle_top" class="handle" type="box" size="0.01 0.025 0.01"
                pos="-0.183 -0.098 0.12"/>
          <geom name="slide_handle_bottom" class="handle" type="box" size="0.01 0.025 0.01"
                pos="-0.183 -0.098 -0.12"/>
        </body>
      </body>

      <!-- Hinge cabinet: two doors about vertical hinges; the right one opens to +1.45. -->
      <body name="hingecab" pos="-0.504 0.28 2.6">
        <geom name="hinge_housing" type="box" size="0.38 0.15 0.2" pos="0 -0.16 0"/>
        <body name="hingeleftdoor" pos="-0.38 -0.32 0">
          <joint name="leftdoorhinge" type="hinge" axis="0 0 1" range="-1.57 0"/>
          <geom name="leftdoor_plate" type="box" size="0.19 0.01 0.19" pos="0.19 -0.02 0"
                mass="0.5"/>
          <geom name="leftdoor_handle" class="handle" type="capsule" size="0.013 0.1"
                pos="0.302 -0.128 0"/>
          <geom name="leftdoor_post_top" class="handle" type="box" size="0.01 0.05 0.01"
                pos="0.302 -0.079 0.08"/>
          <geom name="leftdoor_post_bottom" class="handle" type="box" size="0.01 0.05 0.01"
                pos="0.302 -0.079 -0.08"/>
        </body>
        <body name="hingerightdoor" pos="0.38 -0.32 0">
          <joint name="rightdoorhinge" type="hinge" axis="0 0 1" range="0 1.57"/>
          <geom name="rightdoor_plate" type="box" size="0.19 0.01 0.19" pos="-0.19 -0.02 0"
                mass="0.5"/>
          <geom name="rightdoor_handle" class="handle" type="capsule" size="0.013 0.1"
                pos="-0.302 -0.128 0"/>
          <geom name="rightdoor_post_top" class="handle" type="box" size="0.01 0.05 0.01"
                pos="-0.302 -0.079 0.08"/>
          <geom name="rightdoor_post_bottom" class="handle" type="box" size="0.01 0.05 0.01"
                pos="-0.302 -0.079 -0.08"/>
        </body>
      </body>

      <!-- Microwave on the counter, yawed 0.3 rad; its door opens toward the robot to -2.094. -->
      <body name="microwave" pos="-0.75 -0.025 1.6" euler="0 0 0.3">
        <geom name="microwave_housing" type="box" size="0.27 0.17 0.19" pos="-0.086 0.03 0.2"/>
        <body name="microdoorroot" pos="-0.345 -0.176 0.192">
          <joint name="microjoint" type="hinge" axis="0 0 1" range="-2.094 0"/>
          <geom name="microdoor_plate" type="box" size="0.259 0.012 0.185" pos="0.259 -0.012 0"
                mass="0.2"/>
          <geom name="micro_handle" class="handle" type="capsule" size="0.02 0.13"
                pos="0.475 -0.108 0"/>
          <geom name="micro_handle_top" class="handle" type="box" size="0.01 0.042 0.01"
                pos="0.475 -0.066 0.1"/>
          <geom name="micro_handle_bottom" class="handle" type="box" size="0.01 0.042 0.01"
                pos="0.475 -0.066 -0.1"/>
        </body>
      </body>
    </body>

    <!-- The kettle, free, on the bottom-left burner; its handle runs along x above the body. -->
    <body name="kettle" pos="-0.269 0.35 1.6194" childclass="kettle">
      <freejoint name="kettle_root"/>
      <geom name="kettle_body" type="box" size="0.122 0.122 0.058" pos="0 0 0.058" mass="0.8"/>
      <geom name="kettle_lid" type="cylinder" size="0.09 0.03" pos="0 0 0.14" mass="0.02"/>
      <geom name="kettle_handle" type="capsule" size="0.032 0.1" pos="0 0 0.259"
            euler="0 1.5708 0" mass="0.02" rgba="0.2 0.2 0.22 1"/>
      <geom name="kettle_post_left" type="capsule" size="0.023 0.06" pos="-0.092 0 0.18"
            mass="0.02" rgba="0.2 0.2 0.22 1"/>
      <geom name="kettle_post_right" type="capsule" size="0.023 0.06" pos="0.092 0 0.18"
            mass="0.02" rgba="0.2 0.2 0.22 1"/>
      <geom name="kettle_spout" type="cylinder" size="0.02 0.06" pos="0 -0.15 0.08"
            euler="0.8 0 0" mass="0.0" rgba="0.85 0.85 0.88 1"/>
      <site name="kettle_handle_site" pos="0 0 0.259" size="0.01"/>
    </body>
  </worldbody>

  <equality>
    <!-- Each knob turns its burner: knob = 174 x burner (D4RL oven_asset.xml). -->
    <joint joint1="knob_Joint_1" joint2="burner_Joint_1" polycoef="0 174 0 0 0"/>
    <joint joint1="knob_Joint_2" joint2="burner_Joint_2" polycoef="0 174 0 0 0"/>
    <joint joint1="knob_Joint_3" joint2="burner_Joint_3" polycoef="0 174 0 0 0"/>
    <joint joint1="knob_Joint_4" joint2="burner_Joint_4" polycoef="0 174 0 0 0"/>
    <!-- The lever moves the light: lightswitch = 14 x light. -->
    <joint joint1="lightswitch_joint" joint2="light_joint" polycoef="0 14 0 0 0"/>
  </equality>

  <actuator>
    <!-- Position servos (D4RL actuator0.xml): the Env sets each target from the observed joint
         position plus the commanded velocity times dt. -->
    <position name="panda0_joint1" joint="panda0_joint1" kp="870" forcelimited="true"
              forcerange="-87 87" ctrllimited="true" ctrlrange="-2.9671 2.9671"/>
    <position name="panda0_joint2" joint="panda0_joint2" kp="870" forcelimited="true"
              forcerange="-87 87" ctrllimited="true" ctrlrange="-1.8326 1.8326"/>
    <position name="panda0_joint3" joint="panda0_joint3" kp="870" forcelimited="true"
              forcerange="-87 87" ctrllimited="true" ctrlrange="-2.9671 2.9671"/>
    <position name="panda0_joint4" joint="panda0_joint4" kp="870" forcelimited="true"
              forcerange="-87 87" ctrllimited="true" ctrlrange="-3.1416 0"/>
    <position name="panda0_joint5" joint="panda0_joint5" kp="120" forcelimited="true"
              forcerange="-12 12" ctrllimited="true" ctrlrange="-2.9671 2.9671"/>
    <position name="panda0_joint6" joint="panda0_joint6" kp="120" forcelimited="true"
              forcerange="-12 12" ctrllimited="true" ctrlrange="-3.7525 2.1817"/>
    <position name="panda0_joint7" joint="panda0_joint7" kp="120" forcelimited="true"
              forcerange="-12 12" ctrllimited="true" ctrlrange="-2.9671 2.9671"/>
    <position name="panda0_finger_joint1" joint="panda0_finger_joint1" kp="500"
              forcelimited="true" forcerange="-70 70" ctrllimited="true" ctrlrange="0 0.04"/>
    <position name="panda0_finger_joint2" joint="panda0_finger_joint2" kp="500"
              forcelimited="true" forcerange="-70 70" ctrllimited="true" ctrlrange="0 0.04"/>
  </actuator>
</mujoco>
