#!/usr/bin/env python3
"""Write run.lvm and run.tdms: the clean rig log designs/fit-example-log.csv
(the thesis chain pulled out at 0.1 m/s, friction 0.27, damping 800 N*s/m,
1 % noise) as LabVIEW would record it on the rig: the load cells in volts
(top: 2000 N/V, offset 12 N; bottom: 1500 N/V, offset -5 N, known only
through a calibration table), the encoder in mm, 50 Hz mains hum (0.02 V)
and the winch drive's one-sample spikes (0.4 V, about every 0.25 s) on both
load cells.

Written from the formats' documents (NI: "Specification for the LabVIEW
Measurement File", "TDMS File Format Internal Structure"), independently of
bendrig's readers.  The .lvm file: LVM 2, tab separated, decimal comma,
X_Columns One, two segments, a Comment column.  The .tdms file: group
"Rig", three segments: non-interleaved with a new object list; interleaved
with new raw data indexes (incremental metadata); non-interleaved again,
one channel listed with "same index as before" and a new property.

usage: python3 make-run.py [SRCDIR [OUTDIR]]   (OUTDIR: default beside this script)
"""
import math
import os
import random
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "..")
OUT = sys.argv[2] if len(sys.argv) > 2 else HERE

TOP_SCALE, TOP_OFFSET = 2000.0, 12.0  # N/V, N
BOT_SCALE, BOT_OFFSET = 1500.0, -5.0
HUM_V, HUM_HZ, SPIKE_V = 0.02, 50.0, 0.4


def read_csv(path):
    t, pos, top, bot = [], [], [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("time"):
                continue
            a = line.strip().split(",")
            t.append(float(a[0]))
            pos.append(float(a[1]))
            top.append(float(a[2]))
            bot.append(float(a[3]))
    return t, pos, top, bot


def signals():
    t, pos, top, bot = read_csv(os.path.join(SRC, "designs", "fit-example-log.csv"))
    rng = random.Random(32)
    spikes = set()
    k = 37
    while k < len(t):
        spikes.add(k)
        k += 50 + rng.randint(-7, 7)
    vtop, vbot = [], []
    for i, ti in enumerate(t):
        hum = HUM_V * math.sin(2 * math.pi * HUM_HZ * ti + 0.3)
        spike = SPIKE_V if i in spikes else 0.0
        vtop.append((top[i] - TOP_OFFSET) / TOP_SCALE + hum + spike)
        vbot.append((bot[i] - BOT_OFFSET) / BOT_SCALE + 0.7 * hum + spike)
    enc = [p * 1000.0 for p in pos]
    return t, enc, vtop, vbot


def calibration():
    """Known loads and the bottom cell's readings (V), with 0.5 N of misfit."""
    loads = [0.0, 1000.0, 2000.0, 3000.0, 4000.0, 5000.0]
    misfit = [0.5, -0.5, 0.0, 0.5, -0.5, 0.0]
    return [(q, (q + e - BOT_OFFSET) / BOT_SCALE) for q, e in zip(loads, misfit)]


def lvm_num(v):
    return ("%.6f" % v).replace(".", ",")


def write_lvm(path, t, enc, vtop, vbot):
    dt = t[1] - t[0]
    half = 800
    out = ["LabVIEW Measurement\t", "Writer_Version\t2", "Reader_Version\t2", "Separator\tTab",
           "Decimal_Separator\t,", "Multi_Headings\tNo", "X_Columns\tOne",
           "Time_Pref\tRelative", "Operator\tbendrig", "Date\t2014/05/20",
           "Time\t10:00:00,0", "***End_of_Header***\t", "\t"]
    for s0, s1 in ((0, half), (half, len(t))):
        n = s1 - s0
        out += ["Channels\t3\t\t\t",
                "Samples\t%d\t%d\t%d\t" % (n, n, n),
                "Date\t2014/05/20\t2014/05/20\t2014/05/20\t",
                "Time\t10:00:00,0\t10:00:00,0\t10:00:00,0\t",
                "Y_Unit_Label\tVolts\tmm\tVolts\t",
                "X_Dimension\tTime\tTime\tTime\t",
                "X0\t%s\t%s\t%s\t" % ((lvm_num(t[s0]),) * 3),
                "Delta_X\t%s\t%s\t%s\t" % ((lvm_num(dt),) * 3),
                "***End_of_Header***\t\t\t\t",
                "X_Value\tLoad Cell Top\tEncoder\tLoad Cell Bottom\tComment"]
        for i in range(s0, s1):
            row = "\t".join([lvm_num(t[i]), lvm_num(vtop[i]), "%.4f" % enc[i],
                             lvm_num(vbot[i])]).replace(".", ",")
            if i == s0:
                row += "\tsegment start"
            out.append(row)
        out.append("")
    with open(path, "w", newline="\r\n") as f:
        f.write("\n".join(out) + "\n")


# ---- TDMS ----
T_I32, T_DBL, T_STRING, T_TIME = 3, 10, 0x20, 0x44
META, NEWLIST, RAW, INTERLEAVED = 1 << 1, 1 << 2, 1 << 3, 1 << 5


def tstr(s):
    b = s.encode("utf-8")
    return struct.pack("<I", len(b)) + b


def prop(name, typ, value):
    b = tstr(name) + struct.pack("<I", typ)
    if typ == T_STRING:
        return b + tstr(value)
    if typ == T_DBL:
        return b + struct.pack("<d", value)
    if typ == T_I32:
        return b + struct.pack("<i", value)
    if typ == T_TIME:  # fractions of 2^-64 s, then seconds since 1904
        return b + struct.pack("<Qq", 0, value)
    raise ValueError(typ)


def obj(path, index, props):
    """index: None = no data, 0 = same as before, else the number of values (doubles)."""
    b = tstr(path)
    if index is None:
        b += struct.pack("<I", 0xFFFFFFFF)
    elif index == 0:
        b += struct.pack("<I", 0)
    else:
        b += struct.pack("<IIIQ", 20, T_DBL, 1, index)
    b += struct.pack("<I", len(props)) + b"".join(props)
    return b


def segment(toc, objs, raw):
    meta = struct.pack("<I", len(objs)) + b"".join(objs) if toc & META else b""
    lead = b"TDSm" + struct.pack("<IIQQ", toc, 4713, len(meta) + len(raw), len(meta))
    return lead + meta + raw


def chan_props(unit, dt):
    return [prop("unit_string", T_STRING, unit), prop("wf_increment", T_DBL, dt),
            prop("wf_start_offset", T_DBL, 0.0), prop("wf_start_time", T_TIME, 3483345600),
            prop("wf_samples", T_I32, 1)]


def write_tdms(path, t, enc, vtop, vbot):
    dt = t[1] - t[0]
    names = ["/'Rig'/'Load Cell Top'", "/'Rig'/'Encoder'", "/'Rig'/'Load Cell Bottom'"]
    data = [vtop, enc, vbot]
    units = ["V", "mm", "V"]
    dbl = lambda xs: struct.pack("<%dd" % len(xs), *xs)
    # segment 1: 401 samples, new object list, non-interleaved
    n1 = 401
    objs = [obj("/", None, [prop("name", T_STRING, "rig run 1")]),
            obj("/'Rig'", None, [prop("description", T_STRING, "bent-pipe rig, run 1")])]
    objs += [obj(p, n1, chan_props(u, dt)) for p, u in zip(names, units)]
    out = segment(META | NEWLIST | RAW, objs, b"".join(dbl(x[:n1]) for x in data))
    # segment 2: new indexes (200 values), interleaved, 2 chunks: 400 samples
    objs = [obj(p, 200, []) for p in names]
    raw = b"".join(dbl([x[i] for x in data]) for i in range(n1, n1 + 400))
    out += segment(META | RAW | INTERLEAVED, objs, raw)
    # segment 3: one channel listed with the same index and a new property;
    # non-interleaved, 4 chunks of 200: the last 800 samples
    objs = [obj(names[0], 0, [prop("note", T_STRING, "drive on")])]
    raw = b""
    for c in range(4):
        s0 = n1 + 400 + 200 * c
        raw += b"".join(dbl(x[s0:s0 + 200]) for x in data)
    out += segment(META | RAW, objs, raw)
    assert n1 + 400 + 800 == len(t)
    with open(path, "wb") as f:
        f.write(out)


def main():
    t, enc, vtop, vbot = signals()
    write_lvm(os.path.join(OUT, "run.lvm"), t, enc, vtop, vbot)
    write_tdms(os.path.join(OUT, "run.tdms"), t, enc, vtop, vbot)
    with open(os.path.join(OUT, "run-calibration.txt"), "w") as f:
        for q, r in calibration():
            f.write("[%g N, %.7f V]\n" % (q, r))


if __name__ == "__main__":
    main()
