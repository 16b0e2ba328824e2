#!/usr/bin/env python3
"""The engine's view, end to end: the tool writes a binary asset, examples/engine_playback
(linked with flightpath::runtime only) plays it at 60 fps, and every frame it prints equals, bit
for bit, the tool's own JSON samples at those times (from the asset and from the document).
The program holds no Ceres and no nlohmann_json symbol."""
import json
import os
import subprocess
import sys
import tempfile

tool, player, source = sys.argv[1], sys.argv[2], sys.argv[3]
failures = 0
for example in ["camera_timed.json", "drone_loop_banked.json", "orbit_closed.json"]:
    doc = os.path.join(source, "examples", example)
    with tempfile.TemporaryDirectory() as tmp:
        asset = os.path.join(tmp, "path.fpb")
        subprocess.run([tool, "plan", doc, "--format", "fpb", "-o", asset], check=True)
        played = subprocess.run([player, asset], check=True, capture_output=True, text=True).stdout
        rows = [[float(x) for x in line.split()] for line in played.splitlines()]
        for origin in (asset, doc):
            out = subprocess.run([tool, "plan", origin, "--fps", "60"], check=True,
                                 capture_output=True, text=True).stdout
            samples = json.loads(out)["samples"]
            if len(samples) != len(rows):
                print(f"{example} ({origin}): {len(rows)} frames played, {len(samples)} samples")
                failures += 1
                continue
            for k, (row, s) in enumerate(zip(rows, samples)):
                want = [s["time"], *s["position"], *s.get("orientation", [0, 0, 0, 1]), s["speed"]]
                if row != want:
                    print(f"{example} ({origin}) frame {k}: played {row}, tool {want}")
                    failures += 1
                    break
        print(f"{example}: {len(rows)} frames, bit-exact")

# The layering as the linker sees it: nothing of Ceres or nlohmann_json in the player.
try:
    symbols = subprocess.run(["nm", "-C", player], check=True, capture_output=True, text=True).stdout
    for name in ("ceres::", "nlohmann::"):
        if name in symbols:
            print(f"engine_playback holds {name} symbols")
            failures += 1
except FileNotFoundError:
    print("nm not found: symbol check skipped")
sys.exit(1 if failures else 0)
