# Held-out world: four rooms around a plus-shaped wall (11x11), a ring of four doors:
# purple-door0-orange, orange-door1-green, green-door2-yellow, yellow-door3-purple.
#
#  y  x:0123456789A
#  A    ###########
#  9    #oooo#gggg#    room1 orange (top-left)   room2 green (top-right)
#  8    #oooD#gggg#    door1 (5,8) orange-green
#  7    #oBoo#gggg#    block0, a green bin, at (2,7)
#  6    #oooo#gggg#
#  5    ##D#####D##    door0 (2,5) purple-orange   door2 (8,5) green-yellow
#  4    #pppp#yyyy#
#  3    #pppp#yCyy#    block1, a red chair, at (7,3)
#  2    #pApp#yyyy#    agent0 at (2,2) facing east; door3 (5,2) purple-yellow
#  1    #pppp#yyyy#
#  0    ###########    room0 purple (bottom-left)  room3 yellow (bottom-right)
name: plus_purple
grid: {width: 11, height: 11, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: purple, top: 5,  left: 0, bottom: 0, right: 5}
  - {name: room1, colour: orange, top: 10, left: 0, bottom: 5, right: 5}
  - {name: room2, colour: green,  top: 10, left: 5, bottom: 5, right: 10}
  - {name: room3, colour: yellow, top: 5,  left: 5, bottom: 0, right: 10}
doors:
  - {name: door0, top: 5, left: 2, bottom: 5, right: 2}
  - {name: door1, top: 8, left: 5, bottom: 8, right: 5}
  - {name: door2, top: 5, left: 8, bottom: 5, right: 8}
  - {name: door3, top: 2, left: 5, bottom: 2, right: 5}
blocks:
  - {name: block0, shape: bin,   colour: green, x: 2, y: 7}
  - {name: block1, shape: chair, colour: red,   x: 7, y: 3}
agent: {name: agent0, x: 2, y: 2, facing: east}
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
