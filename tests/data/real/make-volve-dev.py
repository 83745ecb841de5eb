#!/usr/bin/env python3
"""Write volve-15_9-F-9A-4dp.dev: the stations of volve-15_9-F-9A.xml (Baker
Hughes MWD, Equinor Volve release) as a Petrel-style .dev, X Y TVD MD, every
number rounded to 4 decimals as a Petrel export with 4 decimals writes them.
X/Y are the file's dispEw/dispNs (no map coordinates in the file).  Rounding
makes straight intervals' chords up to about 1e-4 m longer than their MD
interval.  Usage: python3 make-volve-dev.py > volve-15_9-F-9A-4dp.dev"""
import os
import xml.etree.ElementTree as ET

here = os.path.dirname(os.path.abspath(__file__))
ns = "{http://www.witsml.org/schemas/1series}"
root = ET.parse(os.path.join(here, "volve-15_9-F-9A.xml")).getroot()
print("WELLNAME: 'NO 15/9-F-9 A'")
print("# From volve-15_9-F-9A.xml by make-volve-dev.py, 4 decimals.")
print("# X Y TVD MD")
for st in root.iter(ns + "trajectoryStation"):
    v = {t: float(st.find(ns + t).text) for t in ("md", "tvd", "dispNs", "dispEw")}
    print("%.4f %.4f %.4f %.4f" % (v["dispEw"], v["dispNs"], v["tvd"], v["md"]))
print("-999")
