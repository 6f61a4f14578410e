#!/usr/bin/python3
"""Writes the synthetic worlds in maps/ (map_server format: trinary PGM + YAML).

Deterministic: the same files on every run (seeded). Walls and furniture are axis-aligned boxes
drawn in world coordinates [m]; outside the building is unknown (205), which the simulator treats
as solid. Run from anywhere: scripts/make_worlds.py [OUT_DIR]
"""
import os
import random
import sys

import numpy as np

RES = 0.05
FREE, OCC, UNKNOWN = 254, 0, 205
WALL = 0.15


class World:
    def __init__(self, name, width, height, margin=0.5):
        """An empty world of width x height metres of interior, origin at (-margin, -margin)."""
        self.name = name
        self.origin = (-margin, -margin)
        self.w = int(round((width + 2 * margin) / RES))
        self.h = int(round((height + 2 * margin) / RES))
        # rows: index 0 = bottom (world y = origin), flipped when written
        self.img = np.full((self.h, self.w), UNKNOWN, dtype=np.uint8)
        self.route = []

    def _box(self, x0, y0, x1, y1, value):
        c0 = int(round((min(x0, x1) - self.origin[0]) / RES))
        c1 = int(round((max(x0, x1) - self.origin[0]) / RES))
        r0 = int(round((min(y0, y1) - self.origin[1]) / RES))
        r1 = int(round((max(y0, y1) - self.origin[1]) / RES))
        self.img[max(r0, 0):max(r1, 0), max(c0, 0):max(c1, 0)] = value

    def free(self, x0, y0, x1, y1):
        self._box(x0, y0, x1, y1, FREE)

    def block(self, x0, y0, x1, y1):
        self._box(x0, y0, x1, y1, OCC)

    def hwall(self, y, x0, x1, doors=()):
        """A horizontal wall centred on y from x0 to x1, with door openings (centre, width)."""
        self._wall(x0, x1, doors, lambda a, b: self.block(a, y - WALL / 2, b, y + WALL / 2))

    def vwall(self, x, y0, y1, doors=()):
        self._wall(y0, y1, doors, lambda a, b: self.block(x - WALL / 2, a, x + WALL / 2, b))

    @staticmethod
    def _wall(a0, a1, doors, draw):
        cuts = sorted((c - w / 2, c + w / 2) for c, w in doors)
        start = a0
        for lo, hi in cuts:
            if lo > start:
                draw(start, lo)
            start = max(start, hi)
        if start < a1:
            draw(start, a1)

    def outline(self, x0, y0, x1, y1):
        """Free interior with a closed wall around it."""
        self.free(x0, y0, x1, y1)
        self.hwall(y0, x0 - WALL / 2, x1 + WALL / 2)
        self.hwall(y1, x0 - WALL / 2, x1 + WALL / 2)
        self.vwall(x0, y0, y1)
        self.vwall(x1, y0, y1)

    def write(self, out_dir, description):
        pgm = os.path.join(out_dir, self.name + ".pgm")
        with open(pgm, "wb") as f:
            f.write(b"P5\n# %s (explorer synthetic world)\n%d %d\n255\n" % (self.name.encode(), self.w, self.h))
            f.write(np.flipud(self.img).tobytes())
        with open(os.path.join(out_dir, self.name + ".yaml"), "w") as f:
            f.write("# %s\n" % description)
            f.write("image: %s.pgm\nresolution: %.2f\norigin: [%.2f, %.2f, 0.0]\n" % (self.name, RES, *self.origin))
            f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
        if self.route:
            with open(os.path.join(out_dir, self.name + "_route.yaml"), "w") as f:
                f.write("# Waypoints [x, y] (world frame, m) of a scripted drive through %s.\n" % self.name)
                f.write("waypoints:\n")
                for x, y in self.route:
                    f.write("  - [%.2f, %.2f]\n" % (x, y))


def office():
    """30 x 16 m: a 2 m corridor along x with six 5 x 7 m rooms on each side, furnished."""
    w = World("office", 30.0, 16.0)
    w.outline(0, 0, 30, 16)
    w.hwall(7.0, 0, 30, doors=[(5 * i + 2.5, 1.0) for i in range(6)])
    w.hwall(9.0, 0, 30, doors=[(5 * i + 2.5, 1.0) for i in range(6)])
    for i in range(1, 6):
        w.vwall(5 * i, 0, 7)
        w.vwall(5 * i, 9, 16)
    rng = random.Random(7)
    for i in range(6):
        x0 = 5 * i
        # desks along the outer walls, a cabinet beside each door
        w.block(x0 + 0.6, 0.4, x0 + 2.0, 1.1)
        w.block(x0 + 3.0, 0.4, x0 + 4.4, 1.1)
        w.block(x0 + 0.6, 14.9, x0 + 2.0, 15.6)
        w.block(x0 + 3.0, 14.9, x0 + 4.4, 15.6)
        w.block(x0 + 4.2, 5.2, x0 + 4.8, 6.7)
        w.block(x0 + 0.2, 9.3, x0 + 0.8, 10.8)
        if rng.random() < 0.5:  # a meeting table in some rooms
            w.block(x0 + 1.8, 3.0, x0 + 3.2, 4.0)
        else:
            w.block(x0 + 1.8, 12.0, x0 + 3.2, 13.0)
    w.route = [(1.5, 8.0)]
    for i in range(6):
        xc = 5 * i + 2.5
        w.route += [(xc, 8.0), (xc, 10.8), (xc, 8.0), (xc, 5.2), (xc, 8.0)]
    w.route.append((28.5, 8.0))
    return w, "Office: 2 m corridor, 12 furnished rooms of 5 x 7 m with 1 m doors (30 x 16 m)."


def apartment():
    """12 x 9 m: living room, kitchen, hallway, two bedrooms and a bathroom, furnished."""
    w = World("apartment", 12.0, 9.0)
    w.outline(0, 0, 12, 9)
    w.vwall(7.0, 0, 5.0, doors=[(3.5, 1.2)])                       # living | kitchen
    w.hwall(5.0, 0, 12, doors=[(2.0, 0.9), (9.5, 0.9)])            # south rooms | hallway
    w.hwall(6.2, 0, 12, doors=[(2.5, 0.9), (7.0, 0.9), (10.5, 0.8)])  # hallway | north rooms
    w.vwall(5.0, 6.2, 9.0)
    w.vwall(9.0, 6.2, 9.0)
    w.block(0.3, 0.3, 2.5, 1.2)     # sofa
    w.block(3.5, 1.8, 4.7, 2.6)     # coffee table
    w.block(5.6, 3.8, 6.7, 4.7)     # shelf
    w.block(7.3, 0.2, 11.8, 0.8)    # kitchen counter
    w.block(9.0, 2.4, 10.2, 3.4)    # dining table
    w.block(0.4, 7.0, 2.4, 8.8)     # bed 1
    w.block(5.4, 7.4, 6.8, 8.8)     # bed 2
    w.block(11.2, 7.6, 11.8, 8.8)   # bathtub end
    w.route = [(1.0, 3.0), (5.0, 3.0), (8.5, 3.5), (5.0, 3.0), (2.0, 3.5), (2.0, 5.6), (2.5, 5.6), (2.5, 6.6), (3.2, 7.6), (2.5, 6.6), (2.5, 5.6),
               (7.0, 5.6), (7.0, 7.6), (7.0, 5.6), (10.5, 5.6), (10.5, 7.2)]
    return w, "Apartment: living room, kitchen, hallway, two bedrooms, bathroom, furniture (12 x 9 m)."


def maze():
    """16 x 16 m perfect maze of 2 m cells (seeded depth-first search) with a few extra loops."""
    n, cell = 8, 2.0
    w = World("maze", n * cell, n * cell)
    w.outline(0, 0, n * cell, n * cell)
    rng = random.Random(3)
    # walls[(i, j, d)] True when the wall east (d=0) or north (d=1) of cell (i, j) stands
    east = [[True] * n for _ in range(n)]
    north = [[True] * n for _ in range(n)]
    seen = [[False] * n for _ in range(n)]
    stack = [(0, 0)]
    seen[0][0] = True
    while stack:
        i, j = stack[-1]
        nbrs = [(i + di, j + dj) for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= i + di < n and 0 <= j + dj < n and not seen[i + di][j + dj]]
        if not nbrs:
            stack.pop()
            continue
        a, b = rng.choice(nbrs)
        if a != i:
            east[min(i, a)][j] = False
        else:
            north[i][min(j, b)] = False
        seen[a][b] = True
        stack.append((a, b))
    for _ in range(6):  # loops, so that there is more than one way round
        i, j = rng.randrange(n - 1), rng.randrange(n - 1)
        (east if rng.random() < 0.5 else north)[i][j] = False
    for i in range(n):
        for j in range(n):
            if i < n - 1 and east[i][j]:
                w.vwall((i + 1) * cell, j * cell - WALL / 2, (j + 1) * cell + WALL / 2)
            if j < n - 1 and north[i][j]:
                w.hwall((j + 1) * cell, i * cell - WALL / 2, (i + 1) * cell + WALL / 2)
    return w, "Maze: 8 x 8 cells of 2 m, 1.85 m corridors, seeded, with loops (16 x 16 m)."


def hall():
    """40 x 30 m hall with pillars, tables and small clutter (seeded)."""
    w = World("hall", 40.0, 30.0)
    w.outline(0, 0, 40, 30)
    for x in range(6, 40, 7):
        for y in range(6, 30, 6):
            w.block(x - 0.25, y - 0.25, x + 0.25, y + 0.25)
    rng = random.Random(11)
    placed = 0
    while placed < 40:
        x, y = rng.uniform(1.5, 37.5), rng.uniform(1.5, 27.5)
        if abs(x - 2) < 2 and abs(y - 2) < 2:
            continue  # keep the start area clear
        sx, sy = rng.uniform(0.4, 1.8), rng.uniform(0.4, 1.2)
        w.block(x, y, x + sx, y + sy)
        placed += 1
    for _ in range(60):  # small clutter: bins, chair legs, boxes
        x, y = rng.uniform(1.0, 39.0), rng.uniform(1.0, 29.0)
        if abs(x - 2) < 2 and abs(y - 2) < 2:
            continue
        s = rng.uniform(0.1, 0.25)
        w.block(x, y, x + s, y + s)
    return w, "Hall: large open hall with pillars, 40 tables and 60 pieces of small clutter (40 x 30 m)."


def annex():
    """10 x 7 m for the robustness tests: a main room with small clutter, a room seen only through
    a slit too narrow for the robot (its frontier is unreachable) and a closed room."""
    w = World("annex", 10.0, 7.0)
    w.outline(0, 0, 10, 7)
    w.vwall(6.0, 0, 7, doors=[(1.5, 0.25)])   # main room | slit room: a 0.25 m slit
    w.hwall(3.5, 6.0, 10.0)                   # slit room | closed room: no door at all
    w.block(1.5, 2.0, 2.5, 2.8)               # a table
    # Two pieces of clutter 0.42 m apart: the clutter test starts between them, inside the
    # inflated zone (clearance 0.21 m < robot radius + safety margin).
    w.block(3.60, 5.00, 3.80, 5.20)
    w.block(4.22, 5.00, 4.42, 5.20)
    rng = random.Random(11)
    placed = 0
    while placed < 14:  # more small clutter (0.08-0.2 m) round them, away from the pair
        x, y = rng.uniform(2.8, 5.4), rng.uniform(3.9, 6.6)
        if abs(x - 4.0) < 0.7 and abs(y - 5.1) < 0.5:
            continue
        s = rng.uniform(0.08, 0.2)
        w.block(x, y, x + s, y + s)
        placed += 1
    return w, "Annex: main room with small clutter, a room behind a 0.25 m slit, a closed room (10 x 7 m)."


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "maps")
    os.makedirs(out, exist_ok=True)
    for make in (office, apartment, maze, hall, annex):
        world, description = make()
        world.write(out, description)
        print("wrote %s (%d x %d cells)" % (world.name, world.w, world.h))


if __name__ == "__main__":
    main()
