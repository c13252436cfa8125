# The paper's experiment (Section VII, Fig. 10): the four environments, theta_max from
# 0.5 to 4.5 degrees in steps of 0.5, robot radius 0.3 m, the layers of Table I.
name: paper
robot: { radius: 0.3 }
theta_max_deg: { from: 0.5, to: 4.5, step: 0.5 }
layers: [[3, 2], [2, 1], [1.5, 1], [1, 0.5], [0.5, 0.375], [0.25, 0.1]]
environments:
  - { name: maze, map: ../maps/maze.yaml }
  - { name: simple, map: ../maps/simple.yaml }      # starts in the lower-left corner (the map's start)
  - { name: open, map: ../maps/open.yaml }
  - { name: cave, map: ../maps/cave.yaml }
output: { dir: ../out/paper }
