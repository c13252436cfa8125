# Held-out real maps: five public Moving AI maps (sources and licences in
# maps/real/SOURCES.md) added after the planner's mechanisms and defaults were chosen on
# real-maps.yaml and the paper's maps, to see whether its results carry over to maps
# nobody tuned it on (docs/PLANNER.md, "Held-out real maps"; lak307d prompted the import's
# default tolerance of one cell, maps/README.md). Paths are relative to this
# file. Planned at the two error bounds of issue 13's targets, from the planner's own start.
#
# Cells (Moving AI maps carry no scale): wide enough for the 0.6 m robot to pass every gap
# one cell wide (0.65 m: the warehouse's gap between shelf halves, the random maps' gaps
# between obstacles), 0.5 m for the lak105d room (its passages are 2 cells and more), and
# 0.25 m for lak307d, a cave 84 cells across (21 m; 0.5 m would make it 42 m of open floor).
name: held-out
robot: { radius: 0.3 }
theta_max_deg: [1.0, 2.0]
environments:
  - { name: warehouse, map: ../maps/real/movingai/pibt2_warehouse.map, cell_size: 0.65 }
  - { name: lak105d, map: ../maps/real/movingai/mapfir_lak105d.map, cell_size: 0.5 }
  - { name: lak307d, map: ../maps/real/movingai/mapfir_lak307d.map, cell_size: 0.25 }
  - { name: random_32_32_10, map: ../maps/real/movingai/mapfir_random-32-32-10.map, cell_size: 0.65 }
  - { name: random_64_64_20, map: ../maps/real/movingai/mapfir_random-64-64-20.map, cell_size: 0.65 }
output: { dir: ../out/held-out }
