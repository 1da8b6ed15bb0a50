#!/usr/bin/env python3
"""Writes assets/scripts/demo.txt: a ten-second drawing session as an input script.

A pen at 240 reports per second (four per 60 Hz tick) sketches a small house under a sun, a
pressure-sensitive wave and a signature-like spiral; a scribble is erased with the pen's eraser;
the last stroke is undone with Ctrl+Z and brought back with Ctrl+Shift+Z.
Deterministic: no randomness, so the committed file is reproducible with this script.
"""
import math
import sys

REPORTS_PER_TICK = 4
lines = ["# sketchstage demo session, written by tools/make_demo_script.py",
         "# 1280x720 canvas, pixels from the top-left, y down; one pen report a quarter tick"]
tick = 30


def stroke(points, pressure, eraser=False, tilt=(12.0, -6.0)):
    """points: list of (x, y); pressure: function of t in [0, 1]."""
    global tick
    n = len(points)
    for i, (x, y) in enumerate(points):
        t = i / max(1, n - 1)
        sub = i % REPORTS_PER_TICK
        ms = (tick + sub / REPORTS_PER_TICK) * 1000.0 / 60.0
        kind = "down" if i == 0 else ("up" if i == n - 1 else "move")
        extra = ""
        if kind != "up":
            extra += f" pressure {pressure(t):.3f} tilt {tilt[0] + 8 * t:.1f} {tilt[1]:.1f}"
        if eraser and kind == "down":
            extra += " eraser"
        lines.append(f"at {tick} pen {kind} {x:.2f} {y:.2f}{extra} time {ms:.2f}")
        if sub == REPORTS_PER_TICK - 1:
            tick += 1
    tick += 12  # the pen lifts and travels


def line(a, b, samples):
    return [(a[0] + (b[0] - a[0]) * i / (samples - 1), a[1] + (b[1] - a[1]) * i / (samples - 1)) for i in range(samples)]


def swell(t):
    return 0.25 + 0.7 * math.sin(math.pi * t)


def firm(t):
    return 0.85


# House: walls, roof, door.
stroke(line((380, 520), (380, 380), 24) + line((380, 380), (600, 380), 36)[1:] + line((600, 380), (600, 520), 24)[1:], firm)
stroke(line((360, 390), (490, 280), 30) + line((490, 280), (620, 390), 30)[1:], swell)
stroke(line((470, 520), (470, 450), 12) + line((470, 450), (510, 450), 8)[1:] + line((510, 450), (510, 520), 12)[1:], firm)
stroke(line((320, 522), (680, 522), 60), lambda t: 0.5 + 0.4 * math.sin(6 * math.pi * t))
# Sun: a circle and rays.
stroke([(860 + 55 * math.cos(a), 200 + 55 * math.sin(a)) for a in [2 * math.pi * i / 64 for i in range(65)]], swell)
for k in range(8):
    a = 2 * math.pi * k / 8
    stroke(line((860 + 75 * math.cos(a), 200 + 75 * math.sin(a)), (860 + 105 * math.cos(a), 200 + 105 * math.sin(a)), 8),
           lambda t: 0.9 - 0.6 * t)
# A scribble, then the eraser sweeps it away.
stroke([(150 + 8 * i, 640 + 18 * math.sin(i * 1.3)) for i in range(30)], firm)
stroke(line((140, 640), (400, 640), 40), lambda t: 1.0, eraser=True)
# Pressure wave and a spiral signature.
stroke([(720 + 3.2 * i, 580 + 40 * math.sin(i / 8.0)) for i in range(100)], lambda t: 0.1 + 0.9 * t)
stroke([(1140 + (6 + 2.2 * a) * math.cos(a), 560 + (6 + 2.2 * a) * math.sin(a)) for a in [i * 0.12 for i in range(160)]],
       swell)
# Undo the spiral, then redo it.
tick += 20
lines.append(f"at {tick} key Z ctrl")
tick += 40
lines.append(f"at {tick} key Z ctrl shift")
tick += 60
lines.append(f"at {tick} end")

out = sys.argv[1] if len(sys.argv) > 1 else "assets/scripts/demo.txt"
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"{out}: {len(lines)} lines, {tick + 1} ticks")
