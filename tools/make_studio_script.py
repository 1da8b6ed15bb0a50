#!/usr/bin/env python3
"""Writes assets/scripts/studio_<shape>.txt for each shape below: structuring strokes that grow
the initial oval into an animal profile (neck and head, two ears, four legs, a tail) or a hand
(four fingers, a thumb, the wrist), and the animal with its head lowered and its tail dropped by
posturing drags, and the oval carved by strokes from outside. Each stroke starts inside the shape and is drawn at about
240 px/s, a pen report a tick. Usage: make_studio_script.py [SHAPE [OUT]]"""
import sys

animal = [
    # (points along the stroke, pressure); strokes that start near the contour make thin parts
    ([(735, 315), (780, 250), (820, 200), (860, 170), (900, 160)], 0.8),  # neck and head
    ([(888, 160), (876, 118), (870, 85)], 0.6),                            # ear
    ([(897, 169), (913, 120), (924, 90)], 0.6),                            # ear
    ([(560, 428), (557, 490), (555, 540), (553, 585)], 0.8),              # back leg
    ([(610, 436), (612, 490), (614, 540), (616, 585)], 0.8),              # back leg
    ([(700, 436), (701, 490), (703, 540), (705, 585)], 0.8),              # front leg
    ([(751, 440), (754, 490), (758, 540), (762, 585)], 0.8),              # front leg
    ([(488, 335), (440, 310), (405, 275), (385, 235)], 0.7),              # tail
]

hand = [
    # the oval is the palm; fingers start just inside its top edge, so they are thin details
    ([(545, 297), (535, 200), (525, 135)], 0.7),                          # little finger
    ([(608, 293), (604, 180), (600, 95)], 0.7),                           # ring finger
    ([(672, 293), (675, 175), (679, 75)], 0.7),                           # middle finger
    ([(735, 298), (747, 200), (759, 115)], 0.7),                          # index finger
    ([(772, 385), (850, 360), (910, 310), (950, 255)], 0.7),              # thumb
    ([(640, 395), (640, 500), (640, 610)], 0.9),                          # wrist
]

# Posturing drags on the finished animal: strokes that start on the contour bend the part there.
animal_posed = animal + [
    ([(899.9, 189.4), (915.0, 230.0), (930.0, 270.0)], 0.8),               # lower the head
    ([(381.0, 236.4), (375.0, 280.0), (372.0, 330.0)], 0.8),               # drop the tail
]

# Material removal on the initial oval: strokes that start outside carve; two notches, then a cut
# right across that splits off the left end.
carved = [
    ([(560, 250), (580, 300), (600, 330)], 0.8),                          # notch from above
    ([(720, 480), (700, 420), (690, 380)], 0.8),                          # notch from below
    ([(509, 278), (514, 340), (516, 400), (518, 450)], 0.8),              # a thin cut right across
]

shapes = {"animal": animal, "hand": hand, "animal_posed": animal_posed, "carved": carved}

shape = sys.argv[1] if len(sys.argv) > 1 else "animal"
strokes = shapes[shape]
lines = [f"# sketchstage contour studio: {'an' if shape[0] in 'aeiou' else 'a'} {shape} grown from the initial oval by structuring strokes",
         "# written by tools/make_studio_script.py"]
tick = 10
for points, pressure in strokes:
    samples = []
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        n = max(1, int(((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5 / 4))
        samples += [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n) for i in range(n)]
    samples.append(points[-1])
    for i, (x, y) in enumerate(samples):
        kind = "down" if i == 0 else ("up" if i == len(samples) - 1 else "move")
        extra = f" pressure {pressure}" if kind != "up" else ""
        lines.append(f"at {tick} pen {kind} {x:.1f} {y:.1f}{extra}")
        tick += 1
    tick += 10
lines.append(f"at {tick + 20} end")
out = sys.argv[2] if len(sys.argv) > 2 else f"assets/scripts/studio_{shape}.txt"
with open(out, "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"{out}: {len(lines)} lines, {tick + 21} ticks")
