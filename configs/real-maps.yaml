# The real public maps of maps/real (ROS map_server occupancy grids and Moving AI grid
# maps; sources and licences in maps/real/SOURCES.md), imported on the fly and planned at
# four error bounds. Paths are relative to this file.
#
# Robot and cells: the default 0.3 m disk, except in the TurtleBot3 sandbox, which was
# built for a TurtleBot3 (a Burger is 0.105 m in radius; with 0.3 m the gaps between its
# pillars leave no step). Moving AI maps have no scale: cells of 0.5 m make their 4-cell
# corridors 2 m wide; room-32-32-4 has 1-cell doors, so 0.65 m cells (wider than the robot).
# Starts: the one the planner (adaptive graph, tour) chose at 0.5 degrees on the imported
# map (on the boundary of C), fixed for every
# error bound so that the stacked heat maps compare plans from the same start.
name: real-maps
robot: { radius: 0.3 }
theta_max_deg: [0.5, 1.0, 2.0, 3.0]
environments:
  - { name: depot, map: ../maps/real/ros/nav2_depot/depot.yaml, start: [7.56459002270974, 7.0200000000000005] }
  - { name: tb3_sandbox, map: ../maps/real/ros/nav2_tb3_sandbox/tb3_sandbox.yaml, start: [1.116807280900009, -2.1927786404500056], radius: 0.1 }
  - { name: lse_arena, map: ../maps/real/ros/navtut_lse_arena/lse_arena.yaml, start: [1.1, 1.4875] }
  - { name: arena, map: ../maps/real/movingai/pibt2_arena.map, start: [17.8, 23.549999999999997], cell_size: 0.5 }
  - { name: maze_32_32_4, map: ../maps/real/movingai/pibt2_maze-32-32-4.map, start: [5.399138294029484, 15.2], cell_size: 0.5 }
  - { name: room_32_32_4, map: ../maps/real/movingai/pibt2_room-32-32-4.map, start: [12.000000000000002, 2.475], cell_size: 0.65 }
output: { dir: ../out/real-maps }
