,name: r
robot: 1.0]N4YAM#L9Ex/square.yaml }
