#!/usr/bin/python3
"""Writes the small seed corpora of the libFuzzer harnesses (scripts/bench fuzz) into
src/<pkg>/fuzz/corpus/<harness>/. Deterministic (random.Random(1)); run it again only to change them.

fuzz_map_load inputs are: one byte (bit 0: the image is map.png, else map.pgm), the YAML text, a NUL
byte, the image bytes. The other harnesses read structured values from arbitrary bytes
(FuzzedDataProvider), so their seeds are a few random byte strings of different lengths."""
import os
import random
import struct
import zlib

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))


def png(width, height, rows, colour_type=0):
    """A minimal 8-bit PNG (greyscale, or grey + alpha for colour_type 4)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def pgm(width, height, pixels):
    return b"P5\n# seed\n%d %d\n255\n" % (width, height) + bytes(pixels)


def yaml(image, mode=None, negate=0, origin="[-1.0, -2.5, 0.0]"):
    text = "image: %s\nresolution: 0.05\norigin: %s\nnegate: %d\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" % (
        image, origin, negate)
    if mode:
        text += "mode: %s\n" % mode
    return text.encode()


def write(harness, pkg, name, data):
    folder = os.path.join(ROOT, "src", pkg, "fuzz", "corpus", harness)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def main():
    rng = random.Random(1)
    w, h = 12, 8
    room = [0 if x in (0, w - 1) or y in (0, h - 1) else (205 if x > 8 else 254) for y in range(h) for x in range(w)]
    write("fuzz_map_load", "explorer_core", "pgm_trinary", b"\x00" + yaml("map.pgm") + b"\x00" + pgm(w, h, room))
    write("fuzz_map_load", "explorer_core", "pgm_scale_negate",
          b"\x00" + yaml("map.pgm", "scale", 1) + b"\x00" + pgm(w, h, [rng.randrange(256) for _ in range(w * h)]))
    rows = [room[y * w:(y + 1) * w] for y in range(h)]
    write("fuzz_map_load", "explorer_core", "png_grey", b"\x01" + yaml("map.png", "raw") + b"\x00" + png(w, h, rows))
    rows_alpha = [sum(([v, 0 if v == 205 else 255] for v in r), []) for r in rows]
    write("fuzz_map_load", "explorer_core", "png_alpha",
          b"\x01" + yaml("map.png", "scale") + b"\x00" + png(w, h, rows_alpha, 4))
    write("fuzz_map_load", "explorer_core", "bad_origin", b"\x00" + yaml("map.pgm", origin="[1, 2]") + b"\x00" +
          pgm(w, h, room))
    for harness, pkg in [("fuzz_grid_conversion", "explorer_ros"), ("fuzz_scan_integration", "explorer_mapping"),
                         ("fuzz_frontiers", "explorer_frontiers"), ("fuzz_planner", "explorer_planner"),
                         ("fuzz_path_tracker", "explorer_controller")]:
        for i, n in enumerate((64, 512, 4096)):
            write(harness, pkg, "random_%d" % i, bytes(rng.randrange(256) for _ in range(n)))


if __name__ == "__main__":
    main()
