#!/usr/bin/env python3
"""Write c47-buildup.dev: the positions of the C-47 trajectory as bendrig
computes them (`bendrig survey --format json designs/c47-buildup-survey.csv`,
read from stdin) in ResInsight/Petrel .dev form: WELLNAME line, '#' header
naming the columns, X (East) Y (North) TVD MD plus a DLS column the reader
ignores, in a map grid offset by (461000, 6478000) m, ended by -999.
Usage: bendrig survey --format json ../../../designs/c47-buildup-survey.csv |
       python3 make-dev.py > c47-buildup.dev"""
import json, sys

t = json.load(sys.stdin)
print("WELLNAME: 'C-47 build-up'")
print("# Written by make-dev.py from bendrig's trajectory of designs/c47-buildup-survey.csv.")
print("# X Y TVD MD DLS")
for s in t["stations"]:
    print("%.6f %.6f %.6f %.3f %.4f" % (461000 + s["east"], 6478000 + s["north"], s["tvd"],
                                        s["md"], s["dls"]))
print("-999")
