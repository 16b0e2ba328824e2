#!/usr/bin/env python3
"""The README's table of dips in the lateral caps under a jerk limit: red teams' documents where
the curvature changes faster than a jerk window reaches (a near-cusp, near-repeated keys, a
near-zero handle, coordinates of 10^12 and of 10^-9), each planned with both limits, with the
lateral limit alone and with the jerk limit alone; a `before` binary adds its column.

Usage: tests/bench/jerk_lateral_dips.py [BUILD_DIR/flightpath] [BEFORE_BINARY]
"""
import json
import os
import subprocess
import sys
import tempfile

DOCUMENTS = {
    "near-cusp segment": {
        "segments": [[[0, 0, 0], [10, 10, 0], [0, 10.001, 0], [10, 0, 0]]],
        "timing": {"max_speed": 5, "max_lateral_accel": 1, "max_jerk": 3}},
    "near-repeated keys, closed Catmull–Rom": {
        "keyframes": [[-0.7644, 0.62575, 0.42947], [-0.7644, 0.62575, 0.4294699], [0.7, 0.5, 0.7]],
        "tangents": {"strategy": "catmull-rom"}, "closed": True,
        "timing": {"max_speed": 9, "max_lateral_accel": 0.7, "max_jerk": 4}},
    "near-repeated keys, bisect-limited": {
        "keyframes": [[0.5103, 0.66849, 0.03952], [0.5103, 0.6685, 0.03952], [-0.03, 0.5, -0.9]],
        "tangents": {"strategy": "bisect-limited"},
        "timing": {"max_speed": 3, "max_lateral_accel": 0.02, "max_jerk": 0.05}},
    "near-zero handle, closed Kochanek–Bartels": {
        "keyframes": [[0.8, 0.03, 0.9], [0.3241, -0.3022657, -0.140011],
                      [0.3241, -0.3022659, -0.14001]],
        "tangents": {"strategy": "kochanek-bartels"}, "closed": True,
        "timing": {"max_speed": 30, "max_accel": 0.005, "max_lateral_accel": 0.01,
                   "max_jerk": 40}},
    "coordinates of 10¹², bisect": {
        "keyframes": [[8e11, -8e11, -1e11], [-8e9, 7e11, -1.078e11],
                      [-8e9, 6.531192e11, -1.07829269e11], [-8e9, 6.5312e11, -107828741437.09668]],
        "tangents": {"strategy": "bisect"},
        "timing": {"max_speed": 1e13, "max_accel": 2e11, "max_lateral_accel": 7e9,
                   "max_jerk": 6e14}},
    "coordinates of 10⁻⁹, near-repeated keys": {
        "keyframes": [[9.01085e-10, 3.1735e-10, -3.28623636e-10],
                      [9.01085e-10, 3.1735e-10, -3.286236359653623e-10], [3e-10, -5e-10, -4e-10]],
        "tangents": {"strategy": "catmull-rom"},
        "timing": {"max_speed": 1e-08, "max_accel": 1e-09, "max_lateral_accel": 1e-09,
                   "max_jerk": 2e-06}},
}

SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def duration(binary, document, directory):
    """The planned duration, 3 digits (a power of ten as ·10ⁿ), or the exit code."""
    path = os.path.join(directory, "document.json")
    with open(path, "w") as f:
        json.dump(document, f)
    run = subprocess.run([binary, "plan", path, "--samples", "2"], capture_output=True, text=True,
                         timeout=600)
    if run.returncode:
        return "exit %d" % run.returncode
    text = "%.3g" % json.loads(run.stdout)["duration"]
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = mantissa + "·10" + str(int(exponent)).translate(SUPERSCRIPT)
    return text + " s"


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/flightpath"
    before = sys.argv[2] if len(sys.argv) > 2 else None
    with tempfile.TemporaryDirectory() as directory:
        print("| document |" + (" before |" if before else "") +
              " now | lateral limit alone | jerk limit alone |")
        print("| --- |" + (" --- |" if before else "") + " --- | --- | --- |")
        for name, document in DOCUMENTS.items():
            lateral = json.loads(json.dumps(document))
            del lateral["timing"]["max_jerk"]
            jerk = json.loads(json.dumps(document))
            del jerk["timing"]["max_lateral_accel"]
            cells = [name]
            if before:
                cells.append(duration(before, document, directory))
            cells += [duration(binary, d, directory) for d in (document, lateral, jerk)]
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
