<!-- Any scene's simulator on sim time, optionally with rviz.
     roslaunch launch/sim.launch [scene:=maze2d-large|hopper|walker2d] [mode:=realtime|lockstep]
       [rviz:=true] [drive:=zero|random]
     drive: with no controller attached, publish zero or uniform random actions at the control
     rate so that a locomotion scene visibly moves (and falls, and is reset). -->
<launch>
  <arg name="scene" default="maze2d-large"/>
  <arg name="mode" default="realtime"/>
  <arg name="rviz" default="false"/>
  <arg name="drive" default=""/>
  <!-- Locomotion scenes get a side view following the torso, mazes the top-down view. -->
  <arg name="rviz_config" value="$(eval 'locomotion' if scene in ('hopper', 'walker2d') else 'sim')"/>
  <!-- sim_node drives /clock, so every node of the launch runs on simulation time. -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="hmd_sim" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
  <node if="$(eval drive != '')" pkg="hmd_sim" type="action_driver" name="action_driver"
        output="screen">
    <param name="kind" value="$(arg drive)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/$(arg rviz_config).rviz"/>
</launch>
