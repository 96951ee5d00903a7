# The Cleanup World of the paper (Arumugam et al., RSS 2017) with the Bullet-simulated
# TurtleBot3 Burger as the default body. The paper's robot demo used 1 ft cells, which the
# Burger (0.178 m wide, turning inside a 0.25 m circle) fits. Blocks are 60 % of a cell (18 cm):
# that leaves 6 cm either side in a one-cell door for the drift of odometry-only pushing.
name: cleanup_turtlebot
grid: {width: 9, height: 9, cell_size_m: 0.3048}
# also_called: the corpus's workers saw the red room drawn pink and the blue room purple
# (401 "pink room" and 181 "purple room" commands, labelled roomIsRed and roomIsBlue).
rooms:            # top, left, bottom, right inclusive; boundary = walls; list order = room0, room1, ...
  - {name: room0, colour: red,   top: 4, left: 0, bottom: 0, right: 8, also_called: [pink, orange]}
  - {name: room1, colour: green, top: 8, left: 0, bottom: 4, right: 4}
  - {name: room2, colour: blue,  top: 8, left: 4, bottom: 4, right: 8, also_called: [purple]}
doors:
  - {name: door0, top: 4, left: 6, bottom: 4, right: 6}
  - {name: door1, top: 4, left: 2, bottom: 4, right: 2}
blocks:
  - {name: block0, shape: chair, colour: red, x: 2, y: 2}
agent: {name: agent0, x: 6, y: 6, facing: south}
planners:
  amdp: {plugin: amdp, heuristic: manhattan}
  nh:   {plugin: amdp, heuristic: none}
  base: {plugin: brtdp}
grounders:
  lifted: {plugin: lifted, model: ../models/lifted.model}
  single_rnn: {plugin: single_rnn, model: ../models/cleanup_single_rnn.model}
bodies:
  turtlebot:
    plugin: turtlebot
    urdf: ../robots/turtlebot/turtlebot3_burger.urdf
    controller: ../robots/turtlebot/turtlebot3_burger_controller.yaml
    odometry_noise: 0.0
    seed: 0
    realtime: false
    physics_hz: 240.0
    block_mass_kg: 0.3
    block_friction: 0.4
    block_size_fraction: 0.6
    primitive_timeout_s: 20.0
  grid: {plugin: grid}
bridges:
  dds: {plugin: dds}
defaults: {planner: amdp, grounder: lifted, body: turtlebot, bridge: dds}
# min_confidence 0.2: the lifted grounder then refuses 0.18 % of the paper's test-fold commands
# (strata eval --grounder lifted --protocol paper --trials 3: its calibration curve).
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
