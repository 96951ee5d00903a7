# Held-out world: four rooms in a row (21x6), a door in each shared wall.
#
#  y  x:0123456789ABCDEFGHIJK
#  5    #####################
#  4    #bbbb#rrrr#oooo#gggg#
#  3    #bbbb#rrrrDoooo#gCgg#   door1 (10,3) red-orange; block1, a yellow chair, at (17,3)
#  2    #bAbbDrrrr#oBoo#gggg#   agent0 at (2,2) facing north; door0 (5,2) blue-red; block0, a red basket, at (12,2)
#  1    #bbbb#rrrr#ooooDgggg#   door2 (15,1) orange-green
#  0    #####################   room0 blue, room1 red, room2 orange, room3 green (left to right)
name: row_of_four
grid: {width: 21, height: 6, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: blue,   top: 5, left: 0,  bottom: 0, right: 5}
  - {name: room1, colour: red,    top: 5, left: 5,  bottom: 0, right: 10}
  - {name: room2, colour: orange, top: 5, left: 10, bottom: 0, right: 15}
  - {name: room3, colour: green,  top: 5, left: 15, bottom: 0, right: 20}
doors:
  - {name: door0, top: 2, left: 5,  bottom: 2, right: 5}
  - {name: door1, top: 3, left: 10, bottom: 3, right: 10}
  - {name: door2, top: 1, left: 15, bottom: 1, right: 15}
blocks:
  - {name: block0, shape: basket, colour: red,    x: 12, y: 2}
  - {name: block1, shape: chair,  colour: yellow, x: 17, y: 3}
agent: {name: agent0, x: 2, y: 2, facing: north}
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
