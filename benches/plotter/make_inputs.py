#!/usr/bin/env python3
"""Writes the plotter benchmark inputs (fixed seeds, so every run sees the same files).

random-10k.svg, random-100k.svg: segments of 1-5 mm with random direction, starting inside
10-200 x 10-287 mm of an A4 page, one <line> each. grid-200.svg: the grid of 200 x 200 points
1 mm apart, as its 2 x 200 x 199 unit segments, shuffled, each in a random direction. Its
minimum path count is 396: the 4 x 198 border points that are not corners have odd degree (3),
and a set of paths drawing every segment once needs one path end at each of them.
"""
import math
import random
import sys
from pathlib import Path

HEAD = ('<svg xmlns="http://www.w3.org/2000/svg" width="210mm" height="297mm" '
        'viewBox="0 0 210 297">\n<g stroke="black" fill="none" stroke-width="0.3">\n')
TAIL = '</g>\n</svg>\n'


def random_segments(n, seed):
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        x, y = rng.uniform(10, 200), rng.uniform(10, 287)
        length, angle = rng.uniform(1, 5), rng.uniform(0, 2 * math.pi)
        out.append((x, y, x + length * math.cos(angle), y + length * math.sin(angle)))
    return out


def grid(n, seed):
    rng = random.Random(seed)
    segs = []
    for i in range(n):
        for j in range(n - 1):
            segs.append((10 + j, 10 + i, 11 + j, 10 + i))  # along a row
            segs.append((10 + i, 10 + j, 10 + i, 11 + j))  # along a column
    rng.shuffle(segs)
    return [s if rng.random() < 0.5 else (s[2], s[3], s[0], s[1]) for s in segs]


def write(path, segs):
    with open(path, 'w') as f:
        f.write(HEAD)
        for (a, b, c, d) in segs:
            f.write(f'<line x1="{a:.4f}" y1="{b:.4f}" x2="{c:.4f}" y2="{d:.4f}"/>\n')
        f.write(TAIL)


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else '.')
    out.mkdir(parents=True, exist_ok=True)
    write(out / 'random-10k.svg', random_segments(10_000, 10))
    write(out / 'random-100k.svg', random_segments(100_000, 100))
    write(out / 'grid-200.svg', grid(200, 200))


if __name__ == '__main__':
    main()
