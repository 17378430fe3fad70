<!-- Replays a bag into rviz: a recorded episode (maze2d_demo.launch record:=true: /scene_markers,
     /plan_levels, /plan, /observation) or any dataset bag (/dataset/trajectory, drawn by
     replay_node, coloured by PTE round).
     roslaunch launch/replay.launch bag:=<file.bag> [rate:=1.0] [keep:=20] [rviz:=true]
     Dataset bags stamp trajectory i at 1 s + i ms: rate:=0.01 shows ten trajectories a second. -->
<launch>
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="keep" default="20"/>
  <arg name="rviz" default="true"/>
  <node pkg="hmd_sim" type="replay_node" name="replay_node" output="screen">
    <param name="keep" value="$(arg keep)"/>
  </node>
  <!-- Stays up after the bag ends so rviz keeps the last drawing. rosbag resolves a relative
       bag path against ~/.ros: pass an absolute one (bag:=$PWD/data/....bag). -->
  <node pkg="rosbag" type="play" name="play" output="log"
        args="--quiet --keep-alive --delay 1 --rate $(arg rate) $(arg bag)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/replay.rviz"/>
</launch>
