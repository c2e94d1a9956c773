#!/usr/bin/env python3
"""Writes resources/winds/sea-breeze.csv: the bundled example of a wind read from a file.

A synthetic sea breeze on a small longitude-latitude grid about a straight north-south coast at
14.2 deg E (sea to the west, land to the east), every three hours over a day: a light background
wind from the south-west, and across the coast a breeze that blows onshore (towards the land)
in the afternoon and offshore, weaker, before dawn. Python's standard library only; run from the
repository's top folder. The numbers are made up to look like a breeze, not taken from any data.
"""
import math

LON0, LAT0, D = 14.2, 54.2, 0.025     # the coast's longitude, the grid's centre latitude, spacing (deg)
NX, NY = 25, 17                       # nodes along longitude and latitude
HOURS = range(0, 25, 3)               # time layers (h on the day's clock)
KM_PER_DEG = 6371.0088 * math.pi / 180.0

def wind(x, y, t):
    """u, v in m/s at x, y km from the coast's centre point, t h."""
    day = math.sin(2.0 * math.pi * (t - 9.0) / 24.0)   # > 0 from 9 h to 21 h, peak at 15 h
    strength = 6.0 * day if day > 0 else 2.5 * day      # the land breeze at night is weaker
    across = math.exp(-(x / 12.0) ** 2)                 # the breeze lives within ~12 km of the coast
    u = 2.0 + strength * across                         # towards the land (east) by day
    v = 1.5 - 0.4 * strength * across * (y / 12.0)      # a little convergence along the coast
    return u, v

with open("resources/winds/sea-breeze.csv", "w") as out:
    out.write("# A synthetic sea breeze (scripts/make-sea-breeze.py): a coast along 14.2 deg E,\n")
    out.write("# the sea to the west; the breeze blows onshore in the afternoon, offshore before dawn.\n")
    out.write("t [h],lon,lat,u [m/s],v [m/s]\n")
    for t in HOURS:
        for j in range(NY):
            for i in range(NX):
                lon = LON0 + D * (i - (NX - 1) / 2)
                lat = LAT0 + D * (j - (NY - 1) / 2)
                x = (lon - LON0) * KM_PER_DEG * math.cos(math.radians(LAT0))
                y = (lat - LAT0) * KM_PER_DEG
                u, v = wind(x, y, t)
                out.write(f"{t},{lon:.3f},{lat:.3f},{u:.3f},{v:.3f}\n")
