"""Script lines of pen strokes and keys, one pen report a tick (docs/input-script.md has the format),
for the tools that write the shipped presentation scripts (make_presentation_script.py,
make_design_script.py)."""
import math


class PenScript:
    def __init__(self, header, first_tick, pressure_on_every_sample=False, rest_after_stroke=20, line_samples=16):
        self.lines = list(header)
        self.line_samples = line_samples
        self.tick = first_tick
        self.every_sample = pressure_on_every_sample
        self.rest = rest_after_stroke

    def stroke(self, points, pressure=0.8):
        for i, (x, y) in enumerate(points):
            action = "down" if i == 0 else "move"
            with_pressure = i == 0 or self.every_sample
            self.lines.append(f"at {self.tick} pen {action} {x:.1f} {y:.1f}" + (f" pressure {pressure}" if with_pressure else ""))
            self.tick += 1
        self.lines.append(f"at {self.tick} pen up {points[-1][0]:.1f} {points[-1][1]:.1f}")
        self.tick += self.rest

    def line(self, a, b, samples=None):
        samples = samples or self.line_samples
        self.stroke([(a[0] + (b[0] - a[0]) * i / samples, a[1] + (b[1] - a[1]) * i / samples) for i in range(samples + 1)])

    def tap(self, p):
        self.stroke([p, (p[0] + 1, p[1] + 1)])

    def circle(self, c, r, clockwise):
        sign = 1 if clockwise else -1
        self.stroke([(c[0] + r * math.cos(-math.pi / 2 + sign * 2 * math.pi * i / 36),
                      c[1] + r * math.sin(-math.pi / 2 + sign * 2 * math.pi * i / 36)) for i in range(37)])

    def key(self, name, wait=10):
        self.lines.append(f"at {self.tick} key {name}")
        self.tick += wait

    def wait(self, ticks):
        self.tick += ticks

    def write(self, out, end_after):
        """Ends the script `end_after` ticks after the last line and writes it to `out`."""
        self.lines.append(f"at {self.tick + end_after} end")
        with open(out, "w") as f:
            f.write("\n".join(self.lines) + "\n")
        print(f"{out}: {self.tick + end_after + 1} ticks")
