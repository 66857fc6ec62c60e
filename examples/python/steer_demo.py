"""Steers to three targets in rigid tissue and draws the needle paths (side and top
views) to steer_demo.png. Uses matplotlib when it is installed; otherwise it draws the
same picture with a few lines of numpy and writes the PNG itself, so a bare
`pip install ./python` is enough. Lengths in units of r.

    python examples/python/steer_demo.py [OUT.png]
"""

import struct
import sys
import zlib

import numpy as np

import needlesteer as ns

TARGETS = [(0.0, -2.0, 3.0), (0.0, 1.5, 4.5), (1.0, 0.0, 5.0)]
COLOURS = [(31, 119, 180), (255, 127, 14), (44, 160, 44)]


def trials():
    out = []
    for t in TARGETS:
        r = ns.steer(np.array(t))
        print(f"target {t}: {r.termination}, error {r.final_error_pct_r:.3f} % r, "
              f"{r.iterations} iterations, inserted {r.inserted_length:.2f} r")
        out.append((np.array(t), r.trace))
    return out


def with_matplotlib(runs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    for (t, tr), c in zip(runs, COLOURS):
        colour = np.array(c) / 255
        for ax, (a, b) in zip(axes, [("z", "y"), ("z", "x")]):
            ax.plot(tr[a], tr[b], color=colour)
            ax.plot(t[2], t["xyz".index(b)], "o", color=colour)
    for ax, lab in zip(axes, ["y", "x"]):
        ax.set_xlabel("z (r)")
        ax.set_ylabel(f"{lab} (r)")
        ax.set_aspect("equal")
        ax.grid(True, alpha=0.3)
    axes[0].set_title("side view")
    axes[1].set_title("top view")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def write_png(path, rgb):
    h, w, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(h))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def without_matplotlib(runs, path):
    size, pad = 400, 20
    img = np.full((size, 2 * size, 3), 255, dtype=np.uint8)
    pts = np.concatenate([np.stack([tr["x"], tr["y"], tr["z"]], 1) for _, tr in runs])
    lo, hi = pts.min(0) - 0.2, pts.max(0) + 0.2
    scale = (size - 2 * pad) / max(hi[2] - lo[2], hi[0] - lo[0], hi[1] - lo[1])
    for (t, tr), c in zip(runs, COLOURS):
        for panel, axis in enumerate([1, 0]):  # side view: y against z; top view: x
            u = pad + (tr["z"] - lo[2]) * scale + panel * size
            v = size - pad - (tr[["x", "y"][axis]] - lo[axis]) * scale
            for a, b in zip(u.astype(int), v.astype(int)):
                img[max(b - 1, 0):b + 1, max(a - 1, 0):a + 1] = c
            tu = int(pad + (t[2] - lo[2]) * scale + panel * size)
            tv = int(size - pad - (t[axis] - lo[axis]) * scale)
            img[max(tv - 4, 0):tv + 4, max(tu - 4, 0):tu + 4] = c
    img[:, size - 1:size + 1] = 160
    write_png(path, img)


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "steer_demo.png"
    runs = trials()
    try:
        with_matplotlib(runs, path)
    except ImportError:
        without_matplotlib(runs, path)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
