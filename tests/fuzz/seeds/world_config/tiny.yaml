name: tiny
grid: {width: 3, height: 3}
rooms:
  - {colour: red, top: 2, left: 0, bottom: 0, right: 2}
agent: {x: 1, y: 1}
planners: {p: {plugin: brtdp}}
bodies: {g: {plugin: grid, slip: 0.5, seed: 3}}
defaults: {planner: p, body: g}
