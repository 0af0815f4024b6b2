#!/usr/bin/env python3
"""Independent ink length of SVG files, with svgelements (transforms, <use>, units applied).

Prints one line per file: the path and the total length in mm of the outline of every visible
shape that is stroked or filled (what `trazo plotter --fill outline` draws), or `skip REASON`
when the file has something the comparison leaves out (text, a mask, clip path, pattern or marker, or a file svgelements
refuses).
"""
import sys

import svgelements as se

MM_PER_PX = 25.4 / 96.0


def stroked_length(path):
    svg = se.SVG.parse(path, reify=True, ppi=96.0)
    total = 0.0
    for e in svg.elements():
        if isinstance(e, se.Text):
            return None
        if not isinstance(e, se.Shape):
            continue
        if e.values.get('visibility') in ('hidden', 'collapse'):
            continue
        painted = [p for p in (e.stroke, e.fill) if p is not None and p.value is not None]
        if not painted:
            continue
        total += se.Path(e).length(error=1e-5)
    return total * MM_PER_PX


# Content that usvg leaves undrawn (mask and clip geometry) while svgelements lists it, and
# paint that is not a shape outline: files with these are left out of the comparison.
LEFT_OUT = ('<mask', '<clipPath', '<pattern', '<marker')

for f in sys.argv[1:]:
    with open(f, encoding='utf-8', errors='replace') as text:
        found = [tag for tag in LEFT_OUT if tag in text.read()]
    if found:
        print(f"{f}\tskip {found[0][1:]}")
        continue
    try:
        length = stroked_length(f)
    except Exception as exc:  # a file svgelements cannot read is left out, with the reason
        print(f"{f}\tskip {type(exc).__name__}")
        continue
    print(f"{f}\tskip text" if length is None else f"{f}\t{length:.6f}")
