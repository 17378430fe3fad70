<!-- Return-guided planning demo: sim + planner + controller, one return-maximising episode.
     roslaunch launch/locomotion_demo.launch [scene:=hopper|walker2d|kitchen] [task:=partial|mixed]
       [model:=DIR] [seed:=0] [controller:=actions|idm] [max_steps:=0] [rviz:=true]
       [record:=true] [bag:=episode.bag] [hold:=seconds] [idm:=true|false]
     kitchen: the Panda through its URDF (robot_state_publisher), the hand's plan per level, the
     task set's subtasks as text; task is the sim node's task set (its default: partial).
     The planner replans every step (Diffuser's locomotion protocol); controller idm acts through
     the model's inverse-dynamics head (model/inverse_dynamics). hold: keep everything up that
     long after the episode (rviz screenshots). -->
<launch>
  <arg name="scene" default="hopper"/>
  <arg name="task" default=""/>
  <!-- The scene's shipped planner (README): hopper-medium-expert's and walker2d-medium's
       HM-Diffuser-X, the task set's HM-Diffuser-X on kitchen. -->
  <arg name="shipped" default="$(eval {'hopper': 'hopper-medium-expert/hmd-x', 'walker2d': 'walker2d-medium/hmd-x', 'kitchen': 'kitchen-' + (task or 'partial') + '/hmd-x'}[scene])"/>
  <arg name="model" default="$(dirname)/../src/hmd_planner/models/extendable/$(arg shipped)"/>
  <arg name="seed" default="0"/>
  <arg name="controller" default="actions"/>
  <arg name="max_steps" default="0"/>
  <arg name="rviz" default="false"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(dirname)/../data/$(arg scene)-demo-episode.bag"/>
  <arg name="hold" default="0"/>
  <!-- The controller node loads model/inverse_dynamics when idm is true (it refuses a missing
       one): the shipped kitchen planners have the head, the shipped hopper and walker2d planners
       act on their planned actions and have none. -->
  <arg name="idm" default="$(eval scene == 'kitchen' or controller == 'idm')"/>
  <arg name="kitchen" value="$(eval scene == 'kitchen')"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="hmd_sim" type="sim_node" name="sim_node" output="log">
    <param name="scene" value="$(arg scene)"/>
    <param name="mode" value="lockstep"/>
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
  <!-- One LibTorch thread, as make eval plans each episode: at these batch sizes a second thread
       is slower, and it sums in another order, so a chaotic walk can part from make eval's. -->
  <node pkg="hmd_planner" type="planner_node" name="planner_node" output="log">
    <param name="model_dir" value="$(arg model)"/>
    <param name="threads" value="1"/>
  </node>
  <node pkg="hmd_planner" type="controller_node" name="controller_node" output="log">
    <param if="$(arg idm)" name="inverse_dynamics" value="$(arg model)/inverse_dynamics"/>
  </node>
  <node pkg="hmd_planner" type="locomotion_demo_node" name="locomotion_demo" output="screen"
        required="true">
    <param name="seed" value="$(arg seed)"/>
    <param name="controller" value="$(arg controller)"/>
    <param name="max_steps" value="$(arg max_steps)"/>
    <param name="hold" value="$(arg hold)"/>
  </node>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="--lz4 -O $(arg bag) /observation /action /plan /scene_markers /tf"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(dirname)/../rviz/$(eval 'kitchen_demo' if kitchen else 'locomotion_demo').rviz"/>
</launch>
