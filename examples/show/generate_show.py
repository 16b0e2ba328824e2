#!/usr/bin/env python3
"""Writes the example drone show: 100 drones from a 10x10 grid on the ground to a ring, a
rotating helix and back to land, plus two stunt drones that cross head-on above the ring.

  show.json            the stunt pair passes 4 m apart: `flightpath check` passes (exit 0)
  show_near_miss.json  the pair passes 2.98 m apart, closest exactly halfway between two frames
                       at 24 fps, where it is already more than 3 m apart: a 24 fps frame check
                       sees no violation, `flightpath check` finds it (exit 5)

Collision-free by construction: drones change formation either vertically (horizontal gaps of
at least 3.77 m stay) or radially at an altitude of their own grid shell (shells 4 m apart),
and the rotation turns the whole helix rigidly. Run: python3 generate_show.py [OUTDIR].
"""
import json
import math
import os
import sys

SIDE = 10          # grid side: SIDE * SIDE drones
SPACING = 6.0      # grid spacing, m
RADIUS = 60.0      # ring and helix radius, m
BASE = 10.0        # altitude of the lifted grid and the lowest shell, m
SHELL_STEP = 4.0   # altitude between grid shells during the radial moves, m
HELIX_STEP = 0.5   # altitude between neighbouring helix slots, m
TURN = math.pi / 2 # the helix's rotation
FPS = 24.0


def r(x):
    return round(x, 6)


def key(p, t):
    return {"position": [r(p[0]), r(p[1]), r(p[2])], "time": r(t)}


def rest(p, t):
    # A key the drone is at rest at (a hover or the ground): a zero tangent, so the curve
    # arrives and leaves along its chords. Catmull-Rom's tangent next to a repeated key is tiny
    # but not zero (1e-11 m/s) and points elsewhere: the path would turn within 1e-11 m of the
    # key, a lateral acceleration of up to 150 m/s² in the last microsecond, which the check's
    # certified peaks find.
    k = key(p, t)
    k["tangent"] = [0, 0, 0]
    return k


def formation_drones():
    cells = []
    for i in range(SIDE):
        for j in range(SIDE):
            x = (i - (SIDE - 1) / 2) * SPACING
            y = (j - (SIDE - 1) / 2) * SPACING
            shell = int(max(abs(i - (SIDE - 1) / 2), abs(j - (SIDE - 1) / 2)))
            cells.append((x, y, shell))
    # Ring slots in the order of the drones' own polar angles: the moves out are nearly radial.
    order = sorted(range(len(cells)), key=lambda k: (math.atan2(cells[k][1], cells[k][0]), k))
    slot = {k: s for s, k in enumerate(order)}
    n = len(cells)
    paths = []
    for k, (x, y, shell) in enumerate(cells):
        s = slot[k]
        angle = -math.pi + 2 * math.pi * (s + 0.5) / n
        zs = BASE + SHELL_STEP * shell
        zh = BASE + HELIX_STEP * s
        ring = lambda a, z: (RADIUS * math.cos(a), RADIUS * math.sin(a), z)
        # The grid position turned by TURN (the square grid maps onto itself).
        xl, yl = x * math.cos(TURN) - y * math.sin(TURN), x * math.sin(TURN) + y * math.cos(TURN)
        keys = [rest((x, y, 0), 0), rest((x, y, 0), 5), key((x, y, BASE), 15),
                key((x, y, zs), 35), rest(ring(angle, zs), 55), rest(ring(angle, zs), 60),
                key(ring(angle, zh), 110)]
        steps = 6
        for q in range(1, steps + 1):
            keys.append(key(ring(angle + TURN * q / steps, zh), 110 + 30 * q / steps))
        end = angle + TURN
        keys += [rest(ring(end, zs), 190), rest(ring(end, zs), 195),
                 key((xl, yl, zs), 215), key((xl, yl, BASE), 230), rest((xl, yl, 0), 240),
                 rest((xl, yl, 0), 245)]  # Landed: at rest before the clock holds it.
        paths.append({"id": "d%03d" % k, "keyframes": keys})
    return paths


def stunt_pair(offset):
    # Head-on at 9.5 m/s each along y = 0 and y = offset at ALT, above the ring (its highest
    # shell is at 26 m while they pass). They meet at t* = 50 + 1/(2 FPS): halfway between two
    # frames, where their x gap is 19/(2 FPS) = 0.40 m. Each ramps up from a hover and down to
    # one at a constant 2 m/s², keys every half second on the exact ramp.
    speed, accel, t0, steps, alt = 9.5, 2.0, 40.0, 20, 34.0
    meet = 50.0 + 0.5 / FPS
    ramp = speed / accel
    reach = speed * speed / (2 * accel)

    def pass_keys(x_start, direction, y):
        x = lambda d: x_start + direction * d
        ts = t0 - ramp
        keys = [rest((x(-reach), y, 0), 0), rest((x(-reach), y, 0), 2),
                rest((x(-reach), y, alt), 30), rest((x(-reach), y, alt), ts)]
        q = 1
        while ts + 0.5 * q < t0:  # The ramp up, ending at t0 at full speed.
            t = ts + 0.5 * q
            keys.append(key((x(-reach + 0.5 * accel * (t - ts) ** 2), y, alt), t))
            q += 1
        for q in range(steps + 1):
            keys.append(key((x(speed * q), y, alt), t0 + q))
        te, d_end = t0 + steps, speed * steps
        q = 1
        while 0.5 * q < ramp:  # The ramp down, to rest.
            u = 0.5 * q
            keys.append(key((x(d_end + speed * u - 0.5 * accel * u * u), y, alt), te + u))
            q += 1
        stop = x(d_end + reach)
        keys += [rest((stop, y, alt), te + ramp), rest((stop, y, alt), te + ramp + 5),
                 rest((stop, y, 0), te + ramp + 35), rest((stop, y, 0), te + ramp + 40)]
        return keys

    x0 = -95.0
    x1 = x0 + 2 * speed * (meet - t0)  # B's x at t0: both reach x0 + speed (t* - t0) at t*.
    return [{"id": "stunt_a", "keyframes": pass_keys(x0, 1, 0.0)},
            {"id": "stunt_b", "keyframes": pass_keys(x1, -1, offset)}]


def show(offset):
    return {"fleet": {
        "defaults": {"tangents": {"strategy": "catmull-rom"},
                     "sampling": {"mode": "time", "fps": FPS}},
        "safety": {"separation": 3, "max_speed_horizontal": 10, "max_speed_up": 2,
                   "max_speed_down": 2, "max_accel": 4, "max_altitude": 150,
                   "geofence": {"min": [-200, -200, -1], "max": [200, 200, 120]}},
        "paths": formation_drones() + stunt_pair(offset)}}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    for name, offset in (("show.json", 4.0), ("show_near_miss.json", 2.98)):
        with open(os.path.join(out, name), "w") as f:
            json.dump(show(offset), f, separators=(",", ":"))
            f.write("\n")


if __name__ == "__main__":
    main()
