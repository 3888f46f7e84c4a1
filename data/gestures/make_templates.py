#!/usr/bin/env python3
"""Writes templates.tsv, hexpen's built-in gesture templates, from the ideal shapes below.

Each gesture is drawn as the project's reference hand would draw it on screen (y down), at
about 100 units, with two or three variants (proportions, start point, one or two strokes).
The output is in the labelled-dataset TSV format of ../shared/data/README.md, so the same reader
loads it and `hexpen gestures eval templates.tsv` can be run on it. Run from this folder:
    python3 make_templates.py > templates.tsv
"""
import math


def polyline(*pts, step=4.0):
    """Points every `step` units along straight segments through pts."""
    out = [pts[0]]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        n = max(1, int(math.hypot(x1 - x0, y1 - y0) / step))
        out += [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n) for i in range(1, n + 1)]
    return out


def curve(f, t0, t1, n=60):
    return [f(t0 + (t1 - t0) * i / n) for i in range(n + 1)]


def scaled(pts, sx, sy):
    return [(x * sx, y * sy) for x, y in pts]


def circle(start):
    return curve(lambda t: (50 + 50 * math.cos(t), 50 + 50 * math.sin(t)), start, start + 2 * math.pi, 64)


def alpha(tail):
    # The nodal cubic x = t^2 - 1, y = t (t^2 - 1): a loop on the left, both tails to the right.
    return curve(lambda t: (40 * (t * t - 1), 40 * t * (t * t - 1)), -tail, tail, 80)


def pigtail(loop):
    # One loop of a prolate cycloid, drawn left to right.
    return curve(lambda t: (16 * (t - loop * math.sin(t)), -16 * (1 - loop * math.cos(t))), 0, 2 * math.pi, 80)


GESTURES = {
    "alpha": [[alpha(1.5)], [alpha(1.35)], [scaled(alpha(1.5), 1.0, 0.8)]],
    "line": [[polyline((0, 0), (100, 0))], [polyline((0, 0), (100, 3))]],
    "circle": [[circle(-math.pi / 2)], [scaled(circle(0), 1.0, 0.85)]],
    "check": [[polyline((0, 50), (30, 85), (100, 0))], [polyline((0, 60), (25, 90), (90, 0))]],
    "caret": [[polyline((0, 100), (50, 0), (100, 100))], [polyline((0, 80), (50, 0), (100, 80))]],
    "v": [[polyline((0, 0), (50, 100), (100, 0))], [polyline((0, 0), (50, 80), (100, 0))]],
    "pigtail": [[pigtail(1.8)], [pigtail(1.5)]],
    "zigzag": [[polyline((0, 0), (20, 60), (40, 0), (60, 60), (80, 0), (100, 60))],
               [polyline((0, 0), (25, 60), (50, 0), (75, 60), (100, 0))]],
    "x": [[polyline((0, 0), (100, 100)), polyline((100, 0), (0, 100))],
          [polyline((0, 0), (100, 100), (100, 0), (0, 100))]],
    "arrow": [[polyline((0, 100), (100, 0), (55, 5), (100, 0), (95, 45))],
              [polyline((0, 100), (100, 0)), polyline((55, 5), (100, 0), (95, 45))]],
    "triangle": [[polyline((50, 0), (100, 87), (0, 87), (50, 0))], [polyline((0, 87), (50, 0), (100, 87), (0, 87))]],
    "rectangle": [[polyline((0, 0), (100, 0), (100, 70), (0, 70), (0, 0))],
                  [polyline((0, 0), (0, 70), (100, 70), (100, 0), (0, 0))]],
}


def main():
    print("# hexpen built-in gesture templates, made by data/gestures/make_templates.py.")
    print("# class\tsubject\tcondition\tindex\tstrokes (x,y,t_ms points; strokes separated by \" | \")")
    for name, variants in GESTURES.items():
        for index, strokes in enumerate(variants):
            t = 0.0
            parts = []
            for stroke in strokes:
                words = []
                for x, y in stroke:
                    words.append(f"{x:.1f},{y:.1f},{t:.0f}")
                    t += 8.0
                parts.append(" ".join(words))
                t += 150.0
            print(f"{name}\thexpen\treference\t{index}\t{' | '.join(parts)}")


if __name__ == "__main__":
    main()
