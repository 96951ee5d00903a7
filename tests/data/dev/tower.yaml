# Development world (grounding dev set, not the held-out set): four rooms stacked 9x13.
#
#  y  x:012345678
#  C    #########
#  B    #rrr#bbb#   room2 red (top-left), room3 blue (top-right)
#  A    #rrrDbbb#   door3 (4,10) red-blue
#  9    #rrr#bbb#
#  8    ##D###D##   door1 (2,8) white-red; door2 (6,8) white-blue
#  7    #wwwwwww#
#  6    #wwwBwww#   room1 white; block1, a green basket, at (4,6)
#  5    #wwwwwww#
#  4    ####D####   door0 (4,4) green-white
#  3    #ggggggg#
#  2    #gXgggAg#   room0 green; block0, a black box, at (2,2); agent0 at (6,2) facing north
#  1    #ggggggg#
#  0    #########
name: tower
grid: {width: 9, height: 13, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: green, top: 4,  left: 0, bottom: 0, right: 8}
  - {name: room1, colour: white, top: 8,  left: 0, bottom: 4, right: 8}
  - {name: room2, colour: red,   top: 12, left: 0, bottom: 8, right: 4}
  - {name: room3, colour: blue,  top: 12, left: 4, bottom: 8, right: 8}
doors:
  - {name: door0, top: 4,  left: 4, bottom: 4,  right: 4}
  - {name: door1, top: 8,  left: 2, bottom: 8,  right: 2}
  - {name: door2, top: 8,  left: 6, bottom: 8,  right: 6}
  - {name: door3, top: 10, left: 4, bottom: 10, right: 4}
blocks:
  - {name: block0, shape: box,    colour: black, x: 2, y: 2}
  - {name: block1, shape: basket, colour: green, x: 4, y: 6}
agent: {name: agent0, x: 6, y: 2, facing: north}
planners:
  amdp: {plugin: amdp, heuristic: manhattan}
  base: {plugin: brtdp}
grounders:
  lifted:     {plugin: lifted,     model: ../../../models/lifted.model}
  single_rnn: {plugin: single_rnn, model: ../../../models/cleanup_single_rnn.model}
bodies:
  grid: {plugin: grid}
defaults: {planner: amdp, grounder: lifted, body: grid}
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
