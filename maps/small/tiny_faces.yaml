# 4 x 3 m room whose outline has very short edges (all shorter than the smallest segment
# layer, 0.25 m):
#  - bottom-left corner chamfered, legs 0.1  -> edge 0.141 m
#  - top-right corner chamfered, legs 0.05   -> edge 0.071 m
#  - a small wall tooth on the bottom wall, 0.15 wide and 0.1 deep
#    (edges 0.1, 0.15, 0.1). Its tip is between two reflex vertices of W, so C keeps
#    a straight face of length 0.15 there (between two arcs of radius 0.3); the chamfer
#    faces and the tooth sides vanish from C (they shrink by about 0.25 and 0.3).
name: tiny_faces
units: m
outer:
  - [0.1, 0.0]
  - [2.0, 0.0]
  - [2.0, 0.1]
  - [2.15, 0.1]
  - [2.15, 0.0]
  - [4.0, 0.0]
  - [4.0, 2.95]
  - [3.95, 3.0]
  - [0.0, 3.0]
  - [0.0, 0.1]
