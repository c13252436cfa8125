# The paper's experiment with the paper's own planner: its graph (Table I layers only) and
# its router (Algorithm 1), as `surecover plan --graph paper --route paper` plans. Fidelity
# runs: the results of Section VII, Fig. 10, reproducible whatever the defaults become.
# The same maps and error bounds as paper.yaml.
name: paper-reference
robot: { radius: 0.3 }
theta_max_deg: { from: 0.5, to: 4.5, step: 0.5 }
layers: [[3, 2], [2, 1], [1.5, 1], [1, 0.5], [0.5, 0.375], [0.25, 0.1]]
graph: paper
route: paper
environments:
  - { name: maze, map: ../maps/maze.yaml }
  - { name: simple, map: ../maps/simple.yaml }      # starts in the lower-left corner (the map's start)
  - { name: open, map: ../maps/open.yaml }
  - { name: cave, map: ../maps/cave.yaml }
output: { dir: ../out/paper-reference }
