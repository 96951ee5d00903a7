# Four rooms around a plus-shaped wall (11x11 cells), four one-cell doors in a ring:
# red-door0-green, green-door1-blue, blue-door2-yellow, yellow-door3-red. Two blocks.
#
#  y  x:0123456789A
#  A    ###########
#  9    #gggg#bbbb#    room1 green (top-left)   room2 blue (top-right)
#  8    #ggggDbBbb#    door1 (5,8) green-blue;  block1, a yellow basket, at (7,8)
#  7    #gggg#bbbb#
#  6    #gggg#bbbb#
#  5    ##D#####D##    door0 (2,5) red-green    door2 (8,5) blue-yellow
#  4    #rrrr#yyyy#
#  3    #rrrr#yyyy#    room0 red (bottom-left)  room3 yellow (bottom-right)
#  2    #rCrrDyyAy#    block0, a red chair, at (2,2); door3 (5,2) red-yellow; agent0 at (8,2) facing north
#  1    #rrrr#yyyy#
#  0    ###########
name: four_rooms
grid: {width: 11, height: 11, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,    top: 5,  left: 0, bottom: 0, right: 5}
  - {name: room1, colour: green,  top: 10, left: 0, bottom: 5, right: 5}
  - {name: room2, colour: blue,   top: 10, left: 5, bottom: 5, right: 10}
  - {name: room3, colour: yellow, top: 5,  left: 5, bottom: 0, right: 10}
doors:
  - {name: door0, top: 5, left: 2, bottom: 5, right: 2}
  - {name: door1, top: 8, left: 5, bottom: 8, right: 5}
  - {name: door2, top: 5, left: 8, bottom: 5, right: 8}
  - {name: door3, top: 2, left: 5, bottom: 2, right: 5}
blocks:
  - {name: block0, shape: chair, colour: red,    x: 2, y: 2}
  - {name: block1, shape: basket, colour: yellow, x: 7, y: 8}
agent: {name: agent0, x: 8, y: 2, facing: north}
planners:
  amdp: {plugin: amdp, heuristic: manhattan}
  nh:   {plugin: amdp, heuristic: none}
  base: {plugin: brtdp}
grounders:
  lifted: {plugin: lifted, model: ../models/lifted.model}
  single_rnn: {plugin: single_rnn, model: ../models/cleanup_single_rnn.model}
bodies:
  grid: {plugin: grid}
  turtlebot:
    plugin: turtlebot
    urdf: ../robots/turtlebot/turtlebot3_burger.urdf
    controller: ../robots/turtlebot/turtlebot3_burger_controller.yaml
bridges:
  dds: {plugin: dds}
defaults: {planner: amdp, grounder: lifted, body: grid, bridge: dds}
# min_confidence 0.2: the lifted grounder then refuses 0.18 % of the paper's test-fold commands
# (strata eval --grounder lifted --protocol paper --trials 3: its calibration curve).
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
