# Held-out world: the plus-shaped layout (11x11) with a broken ring: no door between the
# white and the blue room, so the orange room is the hub of three.
#
#  y  x:0123456789A
#  A    ###########
#  9    #wwww#bbbb#    room1 white (top-left)   room2 blue (top-right)
#  8    #wwww#bbbb#    (no door between white and blue)
#  7    #wwww#bbBb#    block1, an orange basket, at (8,7)
#  6    #wwww#bbbb#
#  5    ##D#####D##    door0 (2,5) red-white; door1 (8,5) blue-orange
#  4    #rrrr#oooo#
#  3    #rrrr#oooo#
#  2    #rPrrDoAoo#    block0, a purple bin, at (2,2); door2 (5,2) red-orange; agent0 at (7,2) facing west
#  1    #rrrr#oooo#
#  0    ###########    room0 red (bottom-left)  room3 orange (bottom-right)
name: plus_white
grid: {width: 11, height: 11, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,    top: 5,  left: 0, bottom: 0, right: 5}
  - {name: room1, colour: white,  top: 10, left: 0, bottom: 5, right: 5}
  - {name: room2, colour: blue,   top: 10, left: 5, bottom: 5, right: 10}
  - {name: room3, colour: orange, top: 5,  left: 5, bottom: 0, right: 10}
doors:
  - {name: door0, top: 5, left: 2, bottom: 5, right: 2}
  - {name: door1, top: 5, left: 8, bottom: 5, right: 8}
  - {name: door2, top: 2, left: 5, bottom: 2, right: 5}
blocks:
  - {name: block0, shape: bin,    colour: purple, x: 2, y: 2}
  - {name: block1, shape: basket, colour: orange, x: 8, y: 7}
agent: {name: agent0, x: 7, y: 2, facing: west}
planners:
  amdp: {plugin: amdp, heuristic: manhattan}
  nh:   {plugin: amdp, heuristic: none}
  base: {plugin: brtdp}
grounders:          # one model per plugin, shared with the shipped worlds (trained on first use)
  lifted:     {plugin: lifted,     model: ../../../models/lifted.model}
  single_rnn: {plugin: single_rnn, model: ../../../models/cleanup_single_rnn.model}
  multi_rnn:  {plugin: multi_rnn,  model: ../../../models/cleanup_multi_rnn.model}
  multi_nn:   {plugin: multi_nn,   model: ../../../models/cleanup_multi_nn.model}
  ibm2:       {plugin: ibm2,       model: ../../../models/cleanup_ibm2.model}
bodies:
  grid: {plugin: grid}
defaults: {planner: amdp, grounder: lifted, body: grid}
# min_confidence 0.2: the shipped worlds' calibrated default for the lifted grounder.
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
