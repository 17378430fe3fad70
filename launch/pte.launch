<!-- Progressive Trajectory Extension as a ROS node: rounds into per-round bags, progress on
     /pte_node/progress (hmd_msgs/PteProgress). Same library and settings as `make pte`.
     roslaunch launch/pte.launch base:=data/maze2d-large-base.bag models:=models/maze2d-large-pte
       out:=data/maze2d-large-pte-linear [scene:=maze2d-large] [strategy:=linear|exponential]
       [rounds:=5] [stitches:=2000 | transitions:=1000000] [seed:=0] -->
<launch>
  <arg name="scene" default="maze2d-large"/>
  <arg name="strategy" default="linear"/>
  <arg name="rounds" default="5"/>
  <arg name="base"/>
  <arg name="models"/>
  <arg name="out"/>
  <arg name="stitches" default="2000"/>
  <arg name="transitions" default="0"/>
  <arg name="seed" default="0"/>
  <arg name="threads" default="2"/>
  <node pkg="hmd_pte" type="pte_node" name="pte_node" output="screen" required="true">
    <param name="scene" value="$(arg scene)"/>
    <param name="strategy" value="$(arg strategy)"/>
    <param name="rounds" value="$(arg rounds)"/>
    <param name="base" value="$(arg base)"/>
    <param name="models" value="$(arg models)"/>
    <param name="out" value="$(arg out)"/>
    <param name="stitches" value="$(arg stitches)"/>
    <param name="transitions" value="$(arg transitions)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="threads" value="$(arg threads)"/>
  </node>
</launch>
