#!/usr/bin/env python3
"""Writes a curved crowd: N paths on concentric arcs GAP apart (radius R + i*GAP), all turning
through the same angle on the same key times, so each pair keeps its offset (i - j)*GAP while
both paths accelerate. The separation sits between one and two gaps: neighbours are within it,
the next ones just outside, every pair near the threshold. The hostile case for a bound that
adds the two paths' accelerations instead of bounding their difference.

  python3 curved_crowd.py N [RADIUS] [SECONDS] [GAP] [SEPARATION] > crowd.json
  (50 m, 4 s, 1 mm and 1.5 GAP by default; a SEPARATION below GAP leaves no pair within it)
  build/flightpath check crowd.json --format json
"""
import json
import math
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
radius = float(sys.argv[2]) if len(sys.argv) > 2 else 50.0
seconds = float(sys.argv[3]) if len(sys.argv) > 3 else 4.0
gap = float(sys.argv[4]) if len(sys.argv) > 4 else 0.001
separation = float(sys.argv[5]) if len(sys.argv) > 5 else 1.5 * gap
keys = 5          # keys on each arc
turn = math.pi / 3  # the angle every path turns through

paths = []
for i in range(n):
    r = radius + i * gap
    frames = []
    for k in range(keys):
        a = turn * k / (keys - 1)
        frames.append({"position": [r * math.cos(a), r * math.sin(a), 10.0],
                       "time": seconds * k / (keys - 1)})
    paths.append({"id": "c%03d" % i, "keyframes": frames})
fleet = {"fleet": {
    "defaults": {"timing": {"ease": "in-out"}},
    "safety": {"separation": separation, "max_speed_horizontal": 1000, "max_speed_up": 1000,
               "max_speed_down": 1000, "max_accel": 1000, "max_altitude": 1000},
    "paths": paths}}
json.dump(fleet, sys.stdout)
sys.stdout.write("\n")
