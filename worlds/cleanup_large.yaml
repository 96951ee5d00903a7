# The paper's "larger domain": every coordinate of cleanup.yaml doubled (17x17 cells); doors
# stay one cell wide.
name: cleanup_large
grid: {width: 17, height: 17, cell_size_m: 0.3048}
# also_called: the corpus's workers saw the red room drawn pink and the blue room purple
# (401 "pink room" and 181 "purple room" commands, labelled roomIsRed and roomIsBlue; 18 say
# "orange room" for the red room).
rooms:
  - {name: room0, colour: red,   top: 8,  left: 0, bottom: 0, right: 16, also_called: [pink, orange]}
  - {name: room1, colour: green, top: 16, left: 0, bottom: 8, right: 8}
  - {name: room2, colour: blue,  top: 16, left: 8, bottom: 8, right: 16, also_called: [purple]}
doors:
  - {name: door0, top: 8, left: 12, bottom: 8, right: 12}
  - {name: door1, top: 8, left: 4,  bottom: 8, right: 4}
blocks:
  - {name: block0, shape: chair, colour: red, x: 4, y: 4}
agent: {name: agent0, x: 12, y: 12, facing: south}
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
