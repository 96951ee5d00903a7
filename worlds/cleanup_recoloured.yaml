# The paper's map with the room colours permuted: the same trained grounder works here because
# the binder maps roomIsBlue to whichever room is blue (room0 now), not to a fixed id.
name: cleanup_recoloured
grid: {width: 9, height: 9, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: blue,  top: 4, left: 0, bottom: 0, right: 8}
  - {name: room1, colour: red,   top: 8, left: 0, bottom: 4, right: 4}
  - {name: room2, colour: green, top: 8, left: 4, bottom: 4, right: 8}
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
  grid: {plugin: grid}
bridges:
  dds: {plugin: dds}
defaults: {planner: amdp, grounder: lifted, body: grid, bridge: dds}
# min_confidence 0.2: the lifted grounder then refuses 0.18 % of the paper's test-fold commands
# (strata eval --grounder lifted --protocol paper --trials 3: its calibration curve).
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
