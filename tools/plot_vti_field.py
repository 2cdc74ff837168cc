#!/usr/bin/python3
"""PNG of a cell field of a fix fvm/gas .vti piece (one rank's piece), log10 colour scale.

    tools/plot_vti_field.py gas/bed_3400_0.vti mu_t 1.7895e-5 mu_t.png

plots field / scale (here mu_t / mu_g) per cell, 12 pixels a cell, log10 from 0 (ratio 1 and
below) to log10 of the largest ratio (at least 1), with the colour bar on the right, and
prints the largest ratio and its cell.  Pure Python (zlib): no plotting library needed.
"""
import math, re, struct, sys, zlib

def read_vti(path, name):
    text = open(path).read()
    ext = [int(v) for v in re.search(r'Piece Extent="([^"]+)"', text).group(1).split()]
    block = re.search(r'Name="%s" format="ascii">\n(.*?)</DataArray>' % name, text, re.S).group(1)
    vals = [float(v) for v in block.split()]
    nx, ny = ext[1] - ext[0], ext[3] - ext[2]
    return nx, ny, vals

def colour(t):  # t in [0,1]: dark blue -> cyan -> yellow -> red
    stops = [(0.0, (20, 20, 90)), (0.35, (0, 170, 220)), (0.7, (250, 230, 40)), (1.0, (200, 20, 20))]
    for (a, ca), (b, cb) in zip(stops, stops[1:]):
        if t <= b:
            w = (t - a) / (b - a)
            return tuple(int(ca[i] + w * (cb[i] - ca[i])) for i in range(3))
    return stops[-1][1]

def png(path, w, h, rows):
    raw = b''.join(b'\x00' + bytes(r) for r in rows)
    def chunk(kind, data):
        c = struct.pack('>I', len(data)) + kind + data
        return c + struct.pack('>I', zlib.crc32(kind + data) & 0xffffffff)
    with open(path, 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) +
                chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))

if len(sys.argv) != 5:
    sys.exit(__doc__)
vti, field, scale, out = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
nx, ny, vals = read_vti(vti, field)
vals = [v / scale for v in vals]
lo, hi = 0.0, max(1.0, math.log10(max(vals)))   # log10 of the ratio, from 1
px = 12
rows = []
for j in reversed(range(ny)):
    row = []
    for i in range(nx):
        t = (math.log10(max(vals[i + nx * j], 1.0)) - lo) / (hi - lo)
        row += list(colour(min(max(t, 0.0), 1.0))) * px
    rows += [row] * px
# colour bar on the right: 2 cells wide
w = nx * px
bar = []
for r in range(ny * px):
    t = 1.0 - r / (ny * px - 1)
    bar.append(list(colour(t)) * (2 * px))
rows = [rows[r] + [255, 255, 255] * px + bar[r] for r in range(len(rows))]
png(out, w + 3 * px, ny * px, rows)
imax = max(range(len(vals)), key=lambda q: vals[q])
print("%s: %d x %d cells, max %s/%g = %.3f at cell (%d, %d); colour log10 from 0 to %.3f" %
      (field, nx, ny, field, scale, vals[imax], imax % nx, imax // nx, hi))
