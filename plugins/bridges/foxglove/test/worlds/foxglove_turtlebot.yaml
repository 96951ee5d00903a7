# foxglove_goals.yaml with the Bullet TurtleBot as its body (odometry, commanded velocity).
name: foxglove_turtlebot
grid: {width: 9, height: 9, cell_size_m: 0.3048}
rooms:
  - {name: room0, colour: red,   top: 4, left: 0, bottom: 0, right: 8}
  - {name: room1, colour: green, top: 8, left: 0, bottom: 4, right: 4}
  - {name: room2, colour: blue,  top: 8, left: 4, bottom: 4, right: 8}
doors:
  - {name: door0, top: 4, left: 6, bottom: 4, right: 6}
  - {name: door1, top: 4, left: 2, bottom: 4, right: 2}
blocks:
  - {name: block0, shape: chair, colour: red, x: 2, y: 2}
agent: {name: agent0, x: 6, y: 6, facing: south}
planners:
  amdp: {plugin: amdp, heuristic: manhattan}
bodies:
  turtlebot:
    plugin: turtlebot
    urdf: ../../../../../robots/turtlebot/turtlebot3_burger.urdf
    controller: ../../../../../robots/turtlebot/turtlebot3_burger_controller.yaml
bridges:
  dds: {plugin: dds, queue_depth: 4}
defaults: {planner: amdp, body: turtlebot, bridge: dds}
