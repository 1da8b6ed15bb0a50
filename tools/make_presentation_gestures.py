#!/usr/bin/env python3
"""Writes the examples the presentation gesture set is trained from (docs/gesture-recognition.md,
"The presentation gesture set"), as JSON lines to OUT (default build/presentation_examples.jsonl;
the trained set in assets/gestures/presentation.json holds them too): the thesis' strokes up, down, left
and right, clockwise and anticlockwise circles, and the next and previous viewpoint chevrons.

Nobody drew these: each example is an ideal shape varied the way hands vary it, from a seeded
generator so the file is the same on every run. Per example: a size of 60 to 160 px, a tilt of up
to 12 degrees, a bow of the path (up to 12% of its size), an uneven pen speed, a start and end
that overshoot or stop short a little, and hand tremor of about 1 px, sampled every 8 ms (a pen at
125 Hz). The times are made up, so every line says "timing": "generated" and the trained set uses
no time feature (a real hand's speed and duration are nothing like a generator's). Train a set
from them with:

    sketchstage gestures train --data build/presentation_examples.jsonl \\
        --out assets/gestures/presentation.json
"""
import json
import math
import random
import sys

EXAMPLES_PER_CLASS = 12
rng = random.Random(20261212)


def line(dx, dy):
    return lambda t: (dx * t, dy * t)


def circle(clockwise):
    # Starting at the top; y grows downward on screen, so clockwise means +angle here.
    sign = 1.0 if clockwise else -1.0
    return lambda t: (math.sin(sign * 2 * math.pi * t * 1.08), -math.cos(sign * 2 * math.pi * t * 1.08))


def chevron(pointing_right):
    # ">" for the next viewpoint, "<" for the previous one: down to the tip, then back down.
    s = 1.0 if pointing_right else -1.0
    def f(t):
        if t < 0.5:
            return (s * 0.6 * (t / 0.5), t / 0.5 * 0.5)
        u = (t - 0.5) / 0.5
        return (s * 0.6 * (1 - u), 0.5 + u * 0.5)
    return f


CLASSES = {
    "up": line(0, -1),
    "down": line(0, 1),
    "left": line(-1, 0),
    "right": line(1, 0),
    "circle_clockwise": circle(True),
    "circle_anticlockwise": circle(False),
    "next_viewpoint": chevron(True),
    "previous_viewpoint": chevron(False),
}


def example(shape):
    size = rng.uniform(60, 160)
    tilt = math.radians(rng.uniform(-12, 12))
    bow = rng.uniform(-0.12, 0.12)
    start, end = rng.uniform(-0.04, 0.03), rng.uniform(0.95, 1.04)
    duration_ms = rng.uniform(250, 700)
    ox, oy = rng.uniform(300, 900), rng.uniform(200, 500)
    points = []
    samples = max(8, int(duration_ms / 8))
    for i in range(samples + 1):
        # Uneven speed: slow at both ends, faster in the middle (a smoothstep of time).
        s = i / samples
        t = start + (end - start) * (3 * s * s - 2 * s * s * s)
        x, y = shape(t)
        x, y = x + bow * math.sin(math.pi * t) * -y, y + bow * math.sin(math.pi * t) * x
        xr = x * math.cos(tilt) - y * math.sin(tilt)
        yr = x * math.sin(tilt) + y * math.cos(tilt)
        points.append([round(ox + size * xr + rng.gauss(0, 0.8)), round(oy + size * yr + rng.gauss(0, 0.8)), round(i * 8)])
    return points


out = sys.argv[1] if len(sys.argv) > 1 else "build/presentation_examples.jsonl"
with open(out, "w") as f:
    for name, shape in CLASSES.items():
        for k in range(EXAMPLES_PER_CLASS):
            # Made-up times: the trained set must not learn them (docs/gesture-recognition.md).
            f.write(json.dumps({"gesture": name, "timing": "generated", "points": example(shape)}) + "\n")
print(f"{out}: {len(CLASSES)} classes x {EXAMPLES_PER_CLASS} examples")
