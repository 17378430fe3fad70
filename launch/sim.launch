<!-- Any scene's simulator on sim time, optionally with rviz.
     roslaunch launch/sim.launch [scene:=maze2d-large|hopper|walker2d|kitchen] [task:=partial|mixed|complete]
       [mode:=realtime|lockstep] [rviz:=true] [drive:=zero|random]
     kitchen: robot_description holds the Panda's URDF and robot_state_publisher draws its links
     from joint_states (sim_node leaves those frames to it).
     drive: with no controller attached, publish zero or uniform random actions at the control
     rate so that a locomotion scene visibly moves (and falls, and is reset). -->
<launch>
  <arg name="scene" default="maze2d-large"/>
  <arg name="mode" default="realtime"/>
  <arg name="rviz" default="false"/>
  <arg name="drive" default=""/>
  <arg name="task" default=""/>
  <arg name="kitchen" value="$(eval scene == 'kitchen')"/>
  <!-- Locomotion scenes get a side view following the torso, the kitchen a view over the
       robot's shoulder, mazes the top-down view. -->
  <arg name="rviz_config"
       value="$(eval 'locomotion' if scene in ('hopper', 'walker2d') else 'kitchen' if scene == 'kitchen' else 'sim')"/>
  <!-- sim_node drives /clock, so every node of the launch runs on simulation time. -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="hmd_sim" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="task" value="$(arg task)"/>
    <rosparam if="$(arg kitchen)" param="tf_skip_bodies">
      [panda0_link1, panda0_link2, panda0_link3, panda0_link4, panda0_link5, panda0_link6,
       panda0_link7, panda0_hand, panda0_leftfinger, panda0_rightfinger]
    </rosparam>
  </node>
  <group if="$(arg kitchen)">
    <param name="robot_description" textfile="$(dirname)/../src/hmd_sim/models/kitchen/panda.urdf"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  </group>
  <node if="$(eval drive != '')" pkg="hmd_sim" type="action_driver" name="action_driver"
        output="screen">
    <param name="kind" value="$(arg drive)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/$(arg rviz_config).rviz"/>
</launch>
