name: bad
grid: {width: 9, height: 9}
rooms:
  - {name: room0, colour: red, top: 4, left: 0, bottom: 0, right: 8}
doors:
  - {top: 3, left: 6, bottom: 3, right: 6}
agent: {x: 6, y: 2, facing: up}
planners: {amdp: {plugin: amdp}}
bodies: {grid: {plugin: grid}}
defaults: {planner: nh, body: grid}
