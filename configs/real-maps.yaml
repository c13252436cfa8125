# The real public maps of maps/real (ROS map_server occupancy grids and Moving AI grid
# maps; sources and licences in maps/real/SOURCES.md), imported on the fly and planned at
# four error bounds. Paths are relative to this file.
#
# Robot and cells: the default 0.3 m disk, except in the TurtleBot3 sandbox, which was
# built for a TurtleBot3 (a Burger is 0.105 m in radius; with 0.3 m the gaps between its
# pillars leave no step). Moving AI maps have no scale: cells of 0.5 m make their 4-cell
# corridors 2 m wide; room-32-32-4 has 1-cell doors, so 0.65 m cells (wider than the robot).
# Starts: the one the planner chose at 0.5 degrees (on the boundary of C), fixed for every
# error bound so that the stacked heat maps compare plans from the same start.
name: real-maps
robot: { radius: 0.3 }
theta_max_deg: [0.5, 1.0, 2.0, 3.0]
environments:
  - { name: depot, map: ../maps/real/ros/nav2_depot/depot.yaml, start: [-4.90715728752538, -7.23] }
  - { name: tb3_sandbox, map: ../maps/real/ros/nav2_tb3_sandbox/tb3_sandbox.yaml, start: [-0.9942552009210233, 2.287882800407975], radius: 0.1 }
  - { name: lse_arena, map: ../maps/real/ros/navtut_lse_arena/lse_arena.yaml, start: [0.35, 2.4000000000000004] }
  - { name: arena, map: ../maps/real/movingai/pibt2_arena.map, start: [21.7, 23.7], cell_size: 0.5 }
  - { name: maze_32_32_4, map: ../maps/real/movingai/pibt2_maze-32-32-4.map, start: [0.8, 13.7], cell_size: 0.5 }
  - { name: room_32_32_4, map: ../maps/real/movingai/pibt2_room-32-32-4.map, start: [7.65, 2.9], cell_size: 0.65 }
output: { dir: ../out/real-maps }
