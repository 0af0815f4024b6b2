#!/usr/bin/env python3
"""Writes the per-command table of docs/gnuplot.md: every command of gnuplot's seven demos
(Debian's gnuplot-doc), run unmodified by `trazo gnuplot -o`, with what trazo did with it.

Usage: docs/gnuplot-demo-table.py TRAZO_BINARY [PICTURE_REPORT...] > table.md

PICTURE_REPORTs are the files `TRAZO_PICTURE_REPORT=FILE cargo test --test gnuplot_pictures`
writes (FILE for the 2D pages, FILE.3d for the 3D ones): the ink agreement of each compared
page with gnuplot's own.
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

DEMOS = ["simple", "param", "surface1", "hidden", "contours", "polar", "using"]
EXAMPLES = "/usr/share/doc/gnuplot/examples"


def commands(text):
    """(line, command text) for every command: continued lines joined, comments dropped."""
    out, buf, start = [], "", None
    for n, raw in enumerate(text.split("\n"), 1):
        line = raw.rstrip("\r")
        if start is None:
            start = n
        if line.endswith("\\"):
            buf += line[:-1]
            continue
        buf += line
        body, quote = "", None
        for ch in buf:
            if quote:
                quote = None if ch == quote else quote
            elif ch in "\"'":
                quote = ch
            elif ch == "#":
                break
            body += ch
        body = " ".join(body.split())
        if body:
            out.append((start, body))
        buf, start = "", None
    return out


def main():
    trazo = os.path.abspath(sys.argv[1])
    scores = {}
    for report in sys.argv[2:]:
        for line in open(report):
            m = re.match(r"(\w+) page (\d+): ([\d.]+) of ours on gnuplot's ink, ([\d.]+)", line)
            if m:
                scores[(m.group(1), int(m.group(2)))] = (float(m.group(3)), float(m.group(4)))
    work = tempfile.mkdtemp()
    for f in os.listdir(EXAMPLES):
        p = os.path.join(EXAMPLES, f)
        if os.path.isfile(p):
            shutil.copy(p, work)
    print("| demo | line | command | trazo |")
    print("|---|---|---|---|")
    for demo in DEMOS:
        run = subprocess.run(
            [trazo, "gnuplot", f"{demo}.dem", "-o", f"t-{demo}-%02d.svg"],
            cwd=work, capture_output=True, text=True)
        notes, error_line, error = {}, None, None
        lines = run.stderr.split("\n")
        for i, l in enumerate(lines):
            m = re.match(rf"trazo gnuplot: {demo}\.dem:(\d+): (.*)", l)
            if m:
                notes.setdefault(int(m.group(1)), []).append(m.group(2))
            m = re.match(rf"trazo: {demo}\.dem:(\d+): (.*)", l)
            if m:
                error_line, error = int(m.group(1)), m.group(2)
        text = open(os.path.join(work, f"{demo}.dem"), encoding="latin-1").read()
        page, in_multiplot = 0, False
        for n, cmd in commands(text):
            word = cmd.split()[0]
            if error_line is not None and n > error_line:
                status = "not reached (stopped above)"
            elif n == error_line:
                status = f"**error**: {error}"
            else:
                parts = []
                if re.match(r"^set multi", cmd):
                    page += 1
                    parts.append(f"page {page} (one page to `unset multiplot`)")
                if re.match(r"^(s?plot|rep(lot)?)\b", cmd) or re.match(r"^(p|sp|rep)\s", cmd):
                    if not in_multiplot:
                        page += 1
                    parts.append(f"page {page}")
                    s = scores.get((demo, page))
                    if s and not in_multiplot:
                        same = "same as gnuplot" if min(s) > 0.85 else "differs from gnuplot"
                        parts.append(f"{same} (ink {s[0]:.2f} / {s[1]:.2f})")
                    elif word.startswith("sp") or "splot" in cmd:
                        parts.append("3D: not compared")
                if re.match(r"^set multi", cmd):
                    in_multiplot = True
                if re.match(r"^unset multi", cmd):
                    in_multiplot = False
                for note in notes.get(n, []):
                    parts.append(note.replace("|", "\\|"))
                status = "; ".join(parts) if parts else "runs"
            shown = cmd if len(cmd) <= 70 else cmd[:67] + "..."
            shown = shown.replace("|", "\\|")
            print(f"| {demo} | {n} | `{shown}` | {status} |")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
