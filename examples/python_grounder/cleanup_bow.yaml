# The paper's Cleanup World with the example Python grounder (bow_grounder.py, numpy): the
# `python` grounder plugin imports `module` from `path` (relative to this file) and hosts `class`.
# The model is trained from the paper's corpus (else the project's) on first use and cached.
name: cleanup
grid: {width: 9, height: 9, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,   top: 4, left: 0, bottom: 0, right: 8, also_called: [pink]}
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
  base: {plugin: brtdp}
grounders:
  bow: {plugin: python, module: bow_grounder, class: BagOfWordsGrounder, path: ., model: ../../models/bow.model}
bodies:
  grid: {plugin: grid}
defaults: {planner: amdp, grounder: bow, body: grid}
run: {max_steps: 255, max_replans: 20, min_confidence: 0.2}
