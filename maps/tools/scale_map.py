#!/usr/bin/env python3
"""Purpose: write a copy of one of our YAML maps with every coordinate multiplied by a
factor (the "same map scaled" family of the graph-scaling measurement, docs/PERFORMANCE.md).
Comments and the start point are dropped; the name gets an _xFACTOR suffix.

Usage: python3 maps/tools/scale_map.py MAP.yaml FACTOR OUT.yaml
"""
import sys

import yaml  # python3-yaml (ci/setup)


def main():
    src, factor, dst = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    with open(src) as f:
        m = yaml.safe_load(f)
    unit = {"m": 1.0, "cm": 0.01, "mm": 0.001}[m.get("units", "m")]
    k = factor * unit
    scale = lambda ring: [[k * x, k * y] for x, y in ring]
    out = {"name": "%s_x%g" % (m["name"], factor), "units": "m", "outer": scale(m["outer"]),
           "holes": [scale(h) for h in m.get("holes", [])]}
    with open(dst, "w") as f:
        yaml.safe_dump(out, f, default_flow_style=None)


if __name__ == "__main__":
    main()
