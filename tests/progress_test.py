#!/usr/bin/env python3
"""Progress on a terminal: `flightpath plan` on a large job, with standard error on a
pseudo-terminal, shows its stages on one line rewritten in place and clears it at the end; an
error after a stage starts on a cleared line; with standard error not a terminal, no escape
codes at all. Usage: progress_test.py FLIGHTPATH"""
import json, os, pty, subprocess, sys, tempfile

tool = sys.argv[1]
CLEAR = b"\r\x1b[K"


def run(args, on_terminal):
    if not on_terminal:
        p = subprocess.run([tool] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        return p.returncode, p.stderr
    master, slave = pty.openpty()
    p = subprocess.run([tool] + args, stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    data = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO once the child's end is closed and drained
            break
        if not chunk:
            break
        data += chunk
    os.close(master)
    return p.returncode, data


def check(condition, what, data):
    if not condition:
        print("FAILED:", what, repr(data))
        sys.exit(1)


with tempfile.TemporaryDirectory() as tmp:
    keys = os.path.join(tmp, "keys.json")
    with open(keys, "w") as f:
        json.dump({"keyframes": [[i, (i * 7919) % 13, (i * 104729) % 5] for i in range(3000)]}, f)
    out = os.path.join(tmp, "out.json")

    code, data = run(["plan", keys, "--samples", "300000", "-o", out], True)
    check(code == 0, "exit 0", data)
    for stage in [b"building the path...", b"building the arc-length map...",
                  b"writing 300000 samples..."]:
        check(CLEAR + b"flightpath: " + stage in data, "stage shown: " + stage.decode(), data)
    check(data.endswith(CLEAR), "line cleared at the end", data)
    check(b"\n" not in data, "one line only", data)
    check(len(json.load(open(out))["samples"]) == 300000, "output intact", data)

    code, data = run(["plan", keys, "--fps", "30", "-o", out + ".2"], True)
    check(code == 3, "exit 3 for time sampling of an untimed path", data)
    error = data[data.rfind(CLEAR) + len(CLEAR):]
    check(error.startswith(b"flightpath: error: /sampling/mode: ") and error.count(b"\n") == 1,
          "the error on a cleared line of its own", data)
    check(not os.path.exists(out + ".2"), "nothing written", data)

    code, data = run(["plan", keys, "--samples", "300000", "-o", out], False)
    check(code == 0 and data == b"", "no progress when standard error is not a terminal", data)
    print("ok")
