#!/usr/bin/env python3
"""Progress on a terminal: `flightpath plan` on a large job, with standard error on a
pseudo-terminal, shows its stages on one line rewritten in place and clears it at the end; an
error after a stage starts on a cleared line; with standard error not a terminal, no escape
codes at all. Usage: progress_test.py FLIGHTPATH"""
import json, os, pty, subprocess, sys, tempfile

tool = sys.argv[1]
CLEAR = b"\r\x1b[K"


def run(args, on_terminal, shared=False):
    """Runs the tool with standard error on a pseudo-terminal (and standard output too when
    shared, as in an interactive shell); returns the exit code and what the terminal got."""
    if not on_terminal:
        p = subprocess.run([tool] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        return p.returncode, p.stderr
    master, slave = pty.openpty()
    p = subprocess.Popen([tool] + args, stdout=slave if shared else subprocess.DEVNULL,
                         stderr=slave)
    os.close(slave)
    data = b""
    while True:  # Read while it runs: a shared terminal's output would fill the pty's buffer.
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO once the child's end is closed and drained
            break
        if not chunk:
            break
        data += chunk
    os.close(master)
    return p.wait(), data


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

    # Standard output on the same terminal: the CSV starts on a cleared line, after the last
    # stage, and nothing clears any of it afterwards.
    code, data = run(["plan", keys, "--samples", "1000", "--format", "csv"], True, shared=True)
    check(code == 0, "exit 0 on a shared terminal", data)
    header = data.find(b"u,s,x,y,z")
    check(header > 0 and data[:header].endswith(CLEAR), "the CSV starts on a cleared line", data)
    csv = data[header:]
    check(CLEAR not in csv and b"flightpath:" not in csv, "no progress inside the CSV", data)
    check(csv.count(b"\n") == 1001 and csv.endswith(b"\n"), "every CSV line intact", data)

    code, data = run(["plan", keys, "--samples", "300000", "-o", out], False)
    check(code == 0 and data == b"", "no progress when standard error is not a terminal", data)
    print("ok")
