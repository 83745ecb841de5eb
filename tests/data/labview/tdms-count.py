#!/usr/bin/env python3
"""Count the channels and samples of TDMS files from the lead-ins and the
metadata alone (NI, "TDMS File Format Internal Structure"; the object-list
rules as npTDMS's tdms_segment.py applies them), without reading a value:
an independent check of `bendrig log`.  Prints "group/channel samples" per
channel in the order the channels first appear.

usage: python3 tdms-count.py FILE.tdms
"""
import struct
import sys

SIZES = {1: 1, 2: 2, 3: 4, 4: 8, 5: 1, 6: 2, 7: 4, 8: 8, 9: 4, 10: 8, 0x19: 4, 0x1A: 8,
         0x21: 1, 0x44: 16}


def count(buf):
    pos, order, counts, index, listing = 0, [], {}, {}, []
    while pos + 28 <= len(buf):
        toc = struct.unpack("<I", buf[pos + 4:pos + 8])[0]
        e = ">" if toc & (1 << 6) else "<"
        nxt, raw = struct.unpack(e + "QQ", buf[pos + 12:pos + 28])
        end = len(buf) if nxt == 2**64 - 1 else pos + 28 + nxt
        p = pos + 28
        if toc & (1 << 1):
            if toc & (1 << 2):
                listing = []
            n = struct.unpack(e + "I", buf[p:p + 4])[0]
            p += 4
            for _ in range(n):
                ln = struct.unpack(e + "I", buf[p:p + 4])[0]
                path = buf[p + 4:p + 4 + ln].decode("utf-8")
                p += 4 + ln
                idx = struct.unpack(e + "I", buf[p:p + 4])[0]
                p += 4
                if idx not in (0, 0xFFFFFFFF):
                    typ, _, nv = struct.unpack(e + "IIQ", buf[p:p + 16])
                    size = struct.unpack(e + "Q", buf[p + 16:p + 24])[0] if typ == 0x20 \
                        else nv * SIZES[typ]
                    index[path] = (nv, size)
                    p += idx - 4
                if path.count("/'") == 2 and path not in counts:
                    order.append(path)
                    counts[path] = 0
                entry = [e2 for e2 in listing if e2[0] == path]
                has = idx != 0xFFFFFFFF
                if entry:
                    entry[0][1] = has
                elif has or path.count("/'") == 2:
                    listing.append([path, has])
                nprop = struct.unpack(e + "I", buf[p:p + 4])[0]
                p += 4
                for _ in range(nprop):
                    ln = struct.unpack(e + "I", buf[p:p + 4])[0]
                    p += 4 + ln
                    typ = struct.unpack(e + "I", buf[p:p + 4])[0]
                    p += 4
                    if typ == 0x20:
                        p += 4 + struct.unpack(e + "I", buf[p:p + 4])[0]
                    else:
                        p += SIZES.get(typ, 16)
        if toc & (1 << 3):
            active = [path for path, has in listing if has]
            chunk = sum(index[a][1] for a in active)
            if chunk:
                for a in active:
                    counts[a] += index[a][0] * ((end - (pos + 28 + raw)) // chunk)
        pos = end
    return order, counts


def main():
    order, counts = count(open(sys.argv[1], "rb").read())
    for path in order:
        g, c = path[2:-1].split("'/'")
        print("%s/%s %d" % (g.replace("''", "'"), c.replace("''", "'"), counts[path]))


if __name__ == "__main__":
    main()
