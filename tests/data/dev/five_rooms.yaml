# Development world (grounding dev set, not the held-out set): three rooms below two, 13x9.
#
#  y  x:0123456789ABC
#  8    #############
#  7    #bbbbb#ggggg#   room3 blue (top-left), room4 green (top-right)
#  6    #bBbbbDgggNg#   block0, a red bag, at (2,6); door4 (6,6) blue-green; block2, a black bin, at (10,6)
#  5    #bbbbb#ggggg#
#  4    ##D#######D##   door2 (2,4) pink-blue; door3 (10,4) grey-green
#  3    #ppp#nnn#yyy#
#  2    #pppDnCnDyAy#   room0 pink, room1 brown, room2 grey; door0 (4,2), door1 (8,2);
#  1    #ppp#nnn#yyy#   block1, a yellow chair, at (6,2); agent0 at (10,2) facing west
#  0    #############
name: five_rooms
grid: {width: 13, height: 9, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: pink,  top: 4, left: 0, bottom: 0, right: 4}
  - {name: room1, colour: brown, top: 4, left: 4, bottom: 0, right: 8}
  - {name: room2, colour: grey,  top: 4, left: 8, bottom: 0, right: 12}
  - {name: room3, colour: blue,  top: 8, left: 0, bottom: 4, right: 6}
  - {name: room4, colour: green, top: 8, left: 6, bottom: 4, right: 12}
doors:
  - {name: door0, top: 2, left: 4,  bottom: 2, right: 4}
  - {name: door1, top: 2, left: 8,  bottom: 2, right: 8}
  - {name: door2, top: 4, left: 2,  bottom: 4, right: 2}
  - {name: door3, top: 4, left: 10, bottom: 4, right: 10}
  - {name: door4, top: 6, left: 6,  bottom: 6, right: 6}
blocks:
  - {name: block0, shape: bag,   colour: red,    x: 2,  y: 6}
  - {name: block1, shape: chair, colour: yellow, x: 6,  y: 2}
  - {name: block2, shape: bin,   colour: black,  x: 10, y: 6}
agent: {name: agent0, x: 10, y: 2, facing: west}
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
