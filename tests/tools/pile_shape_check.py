#!/usr/bin/python3
"""The sandpile analysis's shape measures (cases/sandpile/analyze.py) on surfaces whose
answers are known exactly:
- a cone of 30 degrees: both repose angles 30 degrees (least squares on points of a line),
  and the height's ring ratio that of the cone's own heights;
- a cone whose top is a crater (the centre 4 of 32 units low, flat to r = 0.5 R): the flank's
  angle is still 30 degrees, the 20-80 % window reads lower (it holds the flat top), and the
  height's ring ratio is 28/32 over the ring of R/8-R/3, which lies on the flat top.
Exits 1 on the first measure off by more than round-off."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases", "sandpile"))
from analyze import height_ring_ratio, repose_angles  # noqa: E402

ok = True


def need(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond


dr, R, slope = 1.0, 60.0, math.tan(math.radians(30))
r = [(k + 0.5) * dr for k in range(80)]
cone = [max(0.0, slope * (R - x)) for x in r]
window, flank = repose_angles(r, cone, R)
need(abs(window - 30) < 1e-9 and abs(flank - 30) < 1e-9, "cone: repose %.12f, flank %.12f (30)" % (window, flank))
ring = [c for x, c in zip(r, cone) if R / 8 <= x <= R / 3]
want = (cone[0] + cone[1]) / 2 / (sum(ring) / len(ring))
got = height_ring_ratio(r, cone, R)
need(abs(got - want) < 1e-12 and got > 1, "cone: height ring ratio %.12f (%.12f, above 1: the centre is highest)" % (got, want))

top = slope * R / 2
crater = [(top - 4 * top / 32 if x < 4 else top) if x < R / 2 else c for x, c in zip(r, cone)]
window, flank = repose_angles(r, crater, R)
need(abs(flank - 30) < 1e-9, "crater: flank repose %.12f (30)" % flank)
need(window < 25, "crater: the 20-80 %% window reads %.2f, below the flank's (it holds the flat top)" % window)
got = height_ring_ratio(r, crater, R)
need(abs(got - 28 / 32) < 1e-12, "crater: height ring ratio %.12f (28/32 = 0.875)" % got)
sys.exit(0 if ok else 1)
