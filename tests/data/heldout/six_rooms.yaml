# Held-out world: six rooms in two rows of three (16x11), six doors.
#
#  y  x:0123456789ABCDEF
#  A    ################
#  9    #gggg#pppp#oooo#   room3 green, room4 purple, room5 orange (top row)
#  8    #gCggDppppDoooo#   door3 (5,8) green-purple; door4 (10,8) purple-orange; block2, a blue chair, at (2,8)
#  7    #gggg#ppAp#ooBo#   agent0 at (8,7) facing south; block0, a yellow basket, at (13,7)
#  6    #gggg#pppp#oooo#
#  5    ##D##########D##   door2 (2,5) red-green; door5 (13,5) blue-orange
#  4    #rrrr#yyyy#bbbb#
#  3    #rrrr#yNyy#bbbb#   block1, a green bin, at (7,3)
#  2    #rrrrDyyyyDbbbb#   door0 (5,2) red-yellow; door1 (10,2) yellow-blue
#  1    #rrrr#yyyy#bbbb#
#  0    ################   room0 red, room1 yellow, room2 blue (bottom row)
name: six_rooms
grid: {width: 16, height: 11, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,    top: 5,  left: 0,  bottom: 0, right: 5}
  - {name: room1, colour: yellow, top: 5,  left: 5,  bottom: 0, right: 10}
  - {name: room2, colour: blue,   top: 5,  left: 10, bottom: 0, right: 15}
  - {name: room3, colour: green,  top: 10, left: 0,  bottom: 5, right: 5}
  - {name: room4, colour: purple, top: 10, left: 5,  bottom: 5, right: 10}
  - {name: room5, colour: orange, top: 10, left: 10, bottom: 5, right: 15}
doors:
  - {name: door0, top: 2, left: 5,  bottom: 2, right: 5}
  - {name: door1, top: 2, left: 10, bottom: 2, right: 10}
  - {name: door2, top: 5, left: 2,  bottom: 5, right: 2}
  - {name: door3, top: 8, left: 5,  bottom: 8, right: 5}
  - {name: door4, top: 8, left: 10, bottom: 8, right: 10}
  - {name: door5, top: 5, left: 13, bottom: 5, right: 13}
blocks:
  - {name: block0, shape: basket, colour: yellow, x: 13, y: 7}
  - {name: block1, shape: bin,    colour: green,  x: 7,  y: 3}
  - {name: block2, shape: chair,  colour: blue,   x: 2,  y: 8}
agent: {name: agent0, x: 8, y: 7, facing: south}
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
