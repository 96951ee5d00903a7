# The Cleanup World of the paper (Arumugam et al., RSS 2017): 9x9 cells, three rooms, two doors.
name: cleanup
grid: {width: 9, height: 9, cell_size_m: 0.3048}
# also_called: the corpus's workers saw the red room drawn pink and the blue room purple
# (401 "pink room" and 181 "purple room" commands, labelled roomIsRed and roomIsBlue); 18 commands
# say "orange room", and where it is the destination the label is roomIsRed.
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
  grid: {plugin: grid}
  grid_slip: {plugin: grid, slip: 0.1, seed: 3}   # 10 % of moves go astray: exercises replanning
bridges:
  dds: {plugin: dds}
defaults: {planner: amdp, grounder: lifted, body: grid, bridge: dds}
# min_confidence 0.2: the lifted grounder then refuses 0.18 % of the paper's test-fold commands
# (strata eval --grounder lifted --protocol paper --trials 3: its calibration curve).
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
