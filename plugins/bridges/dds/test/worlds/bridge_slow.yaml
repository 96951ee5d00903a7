# A planner that runs for minutes (bounds start far apart, backups unlimited, a second block
# multiplies the flat state space): for preemption tests. With one block it plans in ~15 s on
# a quiet 2-core machine, too close to the tests' timings; with two, for minutes.
name: bridge_slow
grid: {width: 17, height: 17, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,   top: 8,  left: 0, bottom: 0, right: 16}
  - {name: room1, colour: green, top: 16, left: 0, bottom: 8, right: 8}
  - {name: room2, colour: blue,  top: 16, left: 8, bottom: 8, right: 16}
doors:
  - {name: door0, top: 8, left: 12, bottom: 8, right: 12}
  - {name: door1, top: 8, left: 4,  bottom: 8, right: 4}
blocks:
  - {name: block0, shape: chair, colour: red, x: 4, y: 4}
  - {name: block1, shape: basket, colour: yellow, x: 14, y: 3}
agent: {name: agent0, x: 12, y: 12, facing: south}
planners:
  slow: {plugin: brtdp, upper_init: 1000000.0, lower_init: -1000000.0, max_bellman_updates: 1000000000000,
         max_rollouts: 1000000000000}
bodies:
  grid: {plugin: grid}
bridges:
  dds: {plugin: dds, queue_depth: 2}
defaults: {planner: slow, body: grid, bridge: dds}
