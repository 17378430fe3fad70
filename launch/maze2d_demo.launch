<!-- Maze2D planning demo: sim + planner + controller, one episode from a seeded start to the goal.
     roslaunch launch/maze2d_demo.launch [model:=DIR] [seed:=0] [task:=single|multi]
       [rviz:=true] [record:=true] [bag:=episode.bag] [png:=plan.png] [hold:=seconds]
       [replan_every:=steps] [replan_lookahead:=steps] [candidates:=n]
     hold: keep everything up that long after the episode (rviz screenshots).
     candidates: plans sampled per request, the most wall-free kept: 8 by default, as `make demo`
       (1: the paper protocol, which misses the goal at seed 0; 0: the model's planner.yaml);
       replan_every:=26 candidates:=8 is the closed loop that matches
       the open-loop plan on Large (docs/results-maze2d-large.md, Measurements). -->
<launch>
  <arg name="model" default="$(dirname)/../src/hmd_planner/models/maze2d-large-hmd"/>
  <arg name="scene" default="maze2d-large"/>
  <arg name="seed" default="0"/>
  <arg name="task" default="single"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(dirname)/../data/maze2d-demo-episode.bag"/>
  <arg name="png" default="$(dirname)/../data/maze2d-demo-plan.png"/>
  <arg name="replan_every" default="0"/>
  <arg name="replan_lookahead" default="26"/>
  <arg name="hold" default="0"/>
  <arg name="candidates" default="8"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="hmd_sim" type="sim_node" name="sim_node" output="log">
    <param name="scene" value="$(arg scene)"/>
    <param name="mode" value="lockstep"/>
  </node>
  <node pkg="hmd_planner" type="planner_node" name="planner_node" output="screen">
    <param name="model_dir" value="$(arg model)"/>
    <param name="candidates" value="$(arg candidates)"/>
  </node>
  <node pkg="hmd_planner" type="controller_node" name="controller_node" output="log">
    <param name="replan_every" value="$(arg replan_every)"/>
    <param name="replan_lookahead" value="$(arg replan_lookahead)"/>
  </node>
  <node pkg="hmd_planner" type="maze2d_demo_node" name="maze2d_demo" output="screen" required="true">
    <param name="seed" value="$(arg seed)"/>
    <param name="task" value="$(arg task)"/>
    <param name="png" value="$(arg png)"/>
    <param name="hold" value="$(arg hold)"/>
  </node>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="--lz4 -O $(arg bag) /observation /action /plan /plan_levels /scene_markers /tf"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/hmd.rviz"/>
</launch>
