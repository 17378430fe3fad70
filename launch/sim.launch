<!-- The Maze2D simulator on sim time, optionally with rviz.
     roslaunch launch/sim.launch [scene:=maze2d-large] [mode:=realtime|lockstep] [rviz:=true] -->
<launch>
  <arg name="scene" default="maze2d-large"/>
  <arg name="mode" default="realtime"/>
  <arg name="rviz" default="false"/>
  <!-- sim_node drives /clock, so every node of the launch runs on simulation time. -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="hmd_sim" type="sim_node" name="sim_node" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/sim.rviz"/>
</launch>
