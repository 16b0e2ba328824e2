#!/usr/bin/env python3
"""Writes two parallel straight paths 1e14 m from the origin, one unit of their coordinates
(2^-6 m) apart, flying LENGTH metres at 1e-9 m/s, against a separation of 1 cm: the positions'
rounding at that size (the check's `rounding`, 1.4 m) is above what the separation asks, so no
halving can decide the pair (README "Fleets").

  python3 rounding_pair.py [LENGTH] > pair.json    (LENGTH 1e7 by default: 10^16 s)
  build/flightpath check pair.json --format json
"""
import json
import sys

length = float(sys.argv[1]) if len(sys.argv) > 1 else 1e7
x = 1e14
unit = 2.0 ** -6


def path(name, y):
    return {"id": name, "keyframes": [{"position": [x, x + y, x]},
                                      {"position": [x + length, x + y, x]}],
            "timing": {"speed": 1e-9}}


fleet = {"fleet": {
    "safety": {"separation": 0.01, "max_speed_horizontal": 1000, "max_speed_up": 1000,
               "max_speed_down": 1000, "max_accel": 1000, "max_altitude": 1e15},
    "paths": [path("a", 0.0), path("b", unit)]}}
json.dump(fleet, sys.stdout)
sys.stdout.write("\n")
