<!-- Closed-loop rate of sim_node: one action, one lockstep physics step, one observation, repeated.
     roslaunch launch/sim_loop_bench.launch [steps:=5000]; prints sim_node_closed_loop_hz. -->
<launch>
  <arg name="steps" default="5000"/>
  <node pkg="hmd_sim" type="sim_node" name="sim_node" output="screen">
    <param name="scene" value="maze2d-large"/>
    <param name="mode" value="lockstep"/>
  </node>
  <node pkg="hmd_sim" type="sim_loop_bench" name="sim_loop_bench" output="screen" required="true">
    <param name="steps" value="$(arg steps)"/>
  </node>
</launch>
