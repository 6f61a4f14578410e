#!/usr/bin/python3
"""Writes the exploration corpus: seeded synthetic worlds (map_server format, trinary PGM + YAML)
and one index, corpus.yaml, that also lists the real maps of maps/ (not copied).

    scripts/make_corpus.py [--out DIR] [--seed N]

Deterministic: the same seed writes the same bytes (Python's random.Random, whose stream is fixed
for random() and uniform(); numpy only rasterises). The worlds are judged on, not tuned to, so every
kind varies with the seed. Each world is checked here for a 0.177 m-radius disc robot: it must be
closed (the simulator treats unknown cells and the image border as solid), its reachable area must
not be tiny, and every start must stand with clearance >= radius + 0.1 m in the main reachable
component. A world that fails a check stops the script with its name and the failing value.

Grid convention as in make_worlds.py: array row 0 = world y at the origin (bottom), flipped when
written, so a PGM's top row is the largest y.
"""
import argparse
import math
import os
import random
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from demo_common import load_truth  # noqa: E402

FREE, OCC, UNKNOWN = 254, 0, 205
ROBOT_RADIUS = 0.177        # Kobuki TurtleBot 2 (config/turtlebot2_kobuki.yaml)
START_CLEARANCE = ROBOT_RADIUS + 0.1
STARTS_PER_WORLD = 3
# The real maps of maps/, indexed but not copied (their starts are drawn like the others').
REAL_MAPS = ["yujin_inno_room", "yujin_rnd_hokuyo", "mit_building_31", "willow_2010"]


# ----------------------------------------------------------------------------------------------
# Raster canvas
# ----------------------------------------------------------------------------------------------
class Canvas:
    """width x height metres of interior at `res` m/px, with `margin` metres of unknown round it
    (margin 0: the interior reaches the image's outermost pixels)."""

    def __init__(self, width, height, res, margin=0.3):
        self.res = res
        self.origin = (-margin, -margin)
        self.w = int(round((width + 2 * margin) / res))
        self.h = int(round((height + 2 * margin) / res))
        self.width, self.height = width, height
        self.img = np.full((self.h, self.w), UNKNOWN, dtype=np.uint8)

    def px(self, x, y):
        return int(round((x - self.origin[0]) / self.res)), int(round((y - self.origin[1]) / self.res))

    def rect(self, x0, y0, x1, y1, value):
        """Pixels whose area lies in [x0, x1] x [y0, y1]; at least one pixel across, so that a wall
        as thin as one pixel is never rounded away."""
        c0, r0 = self.px(min(x0, x1), min(y0, y1))
        c1, r1 = self.px(max(x0, x1), max(y0, y1))
        c1, r1 = max(c1, c0 + 1), max(r1, r0 + 1)
        self.img[max(r0, 0):max(r1, 0), max(c0, 0):max(c1, 0)] = value

    def disc(self, x, y, r, value, mask_only=False):
        ys = (np.arange(self.h) + 0.5) * self.res + self.origin[1]
        xs = (np.arange(self.w) + 0.5) * self.res + self.origin[0]
        inside = (xs[None, :] - x) ** 2 + (ys[:, None] - y) ** 2 <= r * r
        if mask_only:
            return inside
        self.img[inside] = value
        return inside

    def line(self, x0, y0, x1, y1, value):
        """A one-pixel line whose pixels are 4-connected: a ray, which steps from a cell to one of
        its 4 neighbours, cannot slip through it diagonally."""
        n = int(math.ceil(math.hypot(x1 - x0, y1 - y0) / self.res * 4)) + 1
        prev = None
        for i in range(n + 1):
            t = i / n
            c = int(math.floor((x0 + t * (x1 - x0) - self.origin[0]) / self.res))
            r = int(math.floor((y0 + t * (y1 - y0) - self.origin[1]) / self.res))
            if prev is not None and c != prev[0] and r != prev[1]:
                self._set(prev[0], r, value)   # close the diagonal step
            self._set(c, r, value)
            prev = (c, r)

    def _set(self, c, r, value):
        if 0 <= r < self.h and 0 <= c < self.w:
            self.img[r, c] = value

    def wall_round_free(self, thickness_px=1):
        """Closes every free region: unknown pixels within `thickness_px` 4-steps of a free pixel
        become walls (thickness 1: a curve one pixel thick that follows the free area's edge)."""
        free = self.img == FREE
        grown = free.copy()
        for _ in range(thickness_px):
            g = grown.copy()
            g[1:, :] |= grown[:-1, :]
            g[:-1, :] |= grown[1:, :]
            g[:, 1:] |= grown[:, :-1]
            g[:, :-1] |= grown[:, 1:]
            grown = g
        self.img[grown & (self.img == UNKNOWN)] = OCC


# ----------------------------------------------------------------------------------------------
# Checks: disc dilation, connected components (numpy + runs, no scipy)
# ----------------------------------------------------------------------------------------------
def dilate_disc(mask, radius_m, res, outside=True):
    """Cells whose centre lies within radius_m of a True cell's centre (as explorer_core::inflate);
    `outside`: beyond the image counts as True (the simulator's border is solid)."""
    rc = int(math.floor(radius_m / res + 1e-9))
    pad = rc + 1
    m = np.pad(mask, pad, constant_values=outside)
    h, w = m.shape
    out = np.zeros_like(m)
    csum = np.concatenate([np.zeros((h, 1), dtype=np.int32), np.cumsum(m, axis=1, dtype=np.int32)], axis=1)
    for dy in range(-rc, rc + 1):
        hw = int(math.floor(math.sqrt(max(0.0, (radius_m / res) ** 2 - dy * dy)) + 1e-9))
        lo = np.clip(np.arange(w) - hw, 0, w)
        hi = np.clip(np.arange(w) + hw + 1, 0, w)
        row_any = (csum[:, hi] - csum[:, lo]) > 0      # horizontal dilation by hw
        if dy >= 0:
            out[dy:, :] |= row_any[:h - dy, :]
        else:
            out[:dy, :] |= row_any[-dy:, :]
    return out[pad:-pad, pad:-pad]


def components(mask):
    """8-connected components of a boolean image: (label image, sizes); labels 1..n, 0 = background.
    Works on horizontal runs with union-find, which is fast in plain Python."""
    h, _ = mask.shape
    runs = []          # (row, start, end) with end exclusive
    row_runs = []
    for r in range(h):
        d = np.diff(np.concatenate(([0], mask[r].astype(np.int8), [0])))
        s, e = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
        first = len(runs)
        runs.extend((r, int(a), int(b)) for a, b in zip(s, e))
        row_runs.append((first, len(runs)))
    parent = list(range(len(runs)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for r in range(1, h):
        i, i_end = row_runs[r]
        j, j_end = row_runs[r - 1]
        while i < i_end and j < j_end:
            _, a0, a1 = runs[i]
            _, b0, b1 = runs[j]
            if a0 <= b1 and b0 <= a1:        # overlapping or diagonally touching (8-connected)
                pa, pb = find(i), find(j)
                if pa != pb:
                    parent[pa] = pb
            if a1 < b1:
                i += 1
            else:
                j += 1
    labels = np.zeros(mask.shape, dtype=np.int32)
    ids = {}
    for k, (r, a, b) in enumerate(runs):
        root = find(k)
        lab = ids.setdefault(root, len(ids) + 1)
        labels[r, a:b] = lab
    sizes = np.bincount(labels.ravel(), minlength=len(ids) + 1)
    sizes[0] = 0
    return labels, sizes


def analyse(grid, res):
    """grid: -1/0/100 (load_truth). Returns free m2, the main reachable component's footprint m2,
    the component's centre mask and the start candidates (clearance >= START_CLEARANCE in it)."""
    free = grid == 0
    blocked = ~free                      # unknown is solid in the simulator
    clear = ~dilate_disc(blocked, ROBOT_RADIUS, res)
    labels, sizes = components(clear)
    if sizes.max() == 0:
        return free.sum() * res * res, 0.0, None, None
    main = labels == int(np.argmax(sizes))
    footprint = dilate_disc(main, ROBOT_RADIUS, res, outside=False) & free
    starts = main & ~dilate_disc(blocked, START_CLEARANCE, res)
    return free.sum() * res * res, footprint.sum() * res * res, main, starts


def draw_starts(rng, starts, res, origin, n):
    cells = np.argwhere(starts)          # (row, col), row-major: a fixed order for the rng
    out = []
    for _ in range(n):
        r, c = cells[rng.randrange(len(cells))]
        x = round(origin[0] + (c + 0.5) * res, 3)
        y = round(origin[1] + (r + 0.5) * res, 3)
        yaw = round(rng.uniform(-math.pi, math.pi), 2)
        # the rounded point must still be in a start cell
        rc = int(math.floor((y - origin[1]) / res)), int(math.floor((x - origin[0]) / res))
        if not starts[rc]:
            raise RuntimeError("start (%.3f, %.3f) rounded out of its cell" % (x, y))
        out.append([x, y, yaw])
    return out


def time_limit(reachable_m2):
    """[sim s] generous: the office (about 430 m2 reachable) completes in 1100-1500 s, i.e. ~3.4
    s/m2; 4 s/m2 + 300 s of start-up and mopping up, rounded up to 100 s."""
    return int(math.ceil((300.0 + 4.0 * reachable_m2) / 100.0) * 100)


# ----------------------------------------------------------------------------------------------
# Generators
# ----------------------------------------------------------------------------------------------
def cave(rng, width, height, res=0.032, tunnels=4, pillars=3):
    """Organic cave: random-walk tunnels of discs, a few chambers, rock pillars, and walls one
    pixel thick along the curved edge of the free area."""
    cv = Canvas(width, height, res, margin=0.2)
    free = np.zeros((cv.h, cv.w), dtype=bool)
    cx, cy = width / 2, height / 2
    edge = 1.0

    def clamp(x, y):
        return min(max(x, edge + 1.2), width - edge - 1.2), min(max(y, edge + 1.2), height - edge - 1.2)

    centres = [(cx, cy)]
    for _ in range(tunnels):
        # each tunnel branches off a point of an earlier one, so the cave spreads out as a tree
        x, y = centres[rng.randrange(len(centres))]
        heading = rng.uniform(-math.pi, math.pi)
        for _ in range(int(rng.uniform(18, 30))):
            heading += rng.uniform(-0.6, 0.6)
            x, y = clamp(x + 0.6 * math.cos(heading), y + 0.6 * math.sin(heading))
            centres.append((x, y))
            free |= cv.disc(x, y, rng.uniform(0.55, 1.1), 0, mask_only=True)
        free |= cv.disc(x, y, rng.uniform(1.2, 1.8), 0, mask_only=True)   # a chamber at the end
    cv.img[free] = FREE
    for _ in range(pillars):       # rock pillars in the open parts (their edges are walls too)
        x, y = rng.uniform(edge, width - edge), rng.uniform(edge, height - edge)
        cv.disc(x, y, rng.uniform(0.15, 0.4), UNKNOWN)
    cv.wall_round_free(1)
    return cv, "organic cave, curved walls one pixel thick"


class Rooms:
    """Rooms by binary space partition: every split wall gets one door, placed after all splits
    between the walls that abut it, so each split joins its two connected halves (the whole floor
    is connected). Splits longer than `corridor_above` become a corridor of `corridor_w`."""

    def __init__(self, rng, width, height, res, wall=0.12, doors=(0.8, 1.0), min_room=2.5, max_room=6.0,
                 corridor_above=None, corridor_w=2.0, margin=0.3, outer_wall=None):
        self.rng, self.res, self.wall = rng, res, max(wall, res)
        self.door_range, self.min_room, self.max_room = doors, min_room, max_room
        self.corridor_above, self.corridor_w = corridor_above, corridor_w
        self.cv = Canvas(width, height, res, margin)
        self.walls = []      # (axis 'v'/'h', coordinate, lo, hi)
        self.rooms = []      # leaves (x0, y0, x1, y1), interior side of the walls
        self.doors = []      # (x, y) door centres
        self.outer = self.wall if outer_wall is None else outer_wall
        self.width, self.height = width, height

    def split(self, x0, y0, x1, y1, depth=0):
        w, h = x1 - x0, y1 - y0
        long_side = max(w, h)
        can = long_side >= 2 * self.min_room + self.wall
        if not can or (long_side <= self.max_room and self.rng.random() < 0.35):
            self.rooms.append((x0, y0, x1, y1))
            return
        vertical = w >= h
        lo, hi = (x0, x1) if vertical else (y0, y1)
        corridor = self.corridor_above is not None and long_side > self.corridor_above
        half = self.corridor_w / 2 if corridor else 0.0
        s = self.rng.uniform(lo + self.min_room + half, hi - self.min_room - half)
        cuts = [s - half, s + half] if corridor else [s]
        for c in cuts:
            self.walls.append(('v', c, y0, y1) if vertical else ('h', c, x0, x1))
        if corridor:
            self.rooms.append((s - half, y0, s + half, y1) if vertical else (x0, s - half, x1, s + half))
        if vertical:
            self.split(x0, y0, cuts[0], y1, depth + 1)
            self.split(cuts[-1], y0, x1, y1, depth + 1)
        else:
            self.split(x0, y0, x1, cuts[0], depth + 1)
            self.split(x0, cuts[-1], x1, y1, depth + 1)

    def place_doors(self):
        """One door per wall, between the walls that abut it (with room for the door's frame)."""
        for axis, c, lo, hi in self.walls:
            stops = [lo, hi]
            for axis2, c2, lo2, hi2 in self.walls:
                if axis2 != axis and lo < c2 < hi and (abs(lo2 - c) < 1e-6 or abs(hi2 - c) < 1e-6):
                    stops.append(c2)
            stops.sort()
            dw = self.rng.uniform(*self.door_range)
            need = dw + self.wall + 0.3
            spans = [(a, b) for a, b in zip(stops, stops[1:]) if b - a >= need]
            if not spans:
                raise RuntimeError("no room for a %.2f m door on wall %s=%.2f [%.2f, %.2f]" % (dw, axis, c, lo, hi))
            a, b = spans[self.rng.randrange(len(spans))]
            m = self.rng.uniform(a + need / 2, b - need / 2)
            self.doors.append(((c, m) if axis == 'v' else (m, c), dw, axis))

    def draw(self, gaps=()):
        """Free interior, the outer wall (on the image's outermost pixels when margin is 0, except
        along `gaps`: (side, lo, hi) with side in 'n','s','e','w', left open), inner walls, doors."""
        cv, t, T = self.cv, self.wall, self.outer
        W, H = self.width, self.height
        cv.rect(0, 0, W, H, FREE)
        cv.rect(0, 0, W, T, OCC)
        cv.rect(0, H - T, W, H, OCC)
        cv.rect(0, 0, T, H, OCC)
        cv.rect(W - T, 0, W, H, OCC)
        for side, lo, hi in gaps:
            if side == 's':
                cv.rect(lo, 0, hi, T, FREE)
            elif side == 'n':
                cv.rect(lo, H - T, hi, H, FREE)
            elif side == 'w':
                cv.rect(0, lo, T, hi, FREE)
            else:
                cv.rect(W - T, lo, W, hi, FREE)
        for axis, c, lo, hi in self.walls:
            if axis == 'v':
                cv.rect(c - t / 2, lo, c + t / 2, hi, OCC)
            else:
                cv.rect(lo, c - t / 2, hi, c + t / 2, OCC)
        for (x, y), dw, axis in self.doors:
            if axis == 'v':
                cv.rect(x - t, y - dw / 2, x + t, y + dw / 2, FREE)
            else:
                cv.rect(x - dw / 2, y - t, x + dw / 2, y + t, FREE)

    def furnish(self, per_room=(0, 2), keep_from_doors=1.0):
        """Boxes against the walls of the rooms (desks, shelves), away from the doors."""
        for x0, y0, x1, y1 in self.rooms:
            if min(x1 - x0, y1 - y0) < 2.2:
                continue                     # corridors and narrow rooms stay empty
            for _ in range(self.rng.randint(*per_room)):
                sx, sy = self.rng.uniform(0.5, 1.4), self.rng.uniform(0.4, 0.7)
                if self.rng.random() < 0.5:
                    sx, sy = sy, sx
                side = self.rng.randrange(4)
                g = self.wall / 2 + 0.05
                if side == 0:
                    bx, by = self.rng.uniform(x0 + g, x1 - g - sx), y0 + g
                elif side == 1:
                    bx, by = self.rng.uniform(x0 + g, x1 - g - sx), y1 - g - sy
                elif side == 2:
                    bx, by = x0 + g, self.rng.uniform(y0 + g, y1 - g - sy)
                else:
                    bx, by = x1 - g - sx, self.rng.uniform(y0 + g, y1 - g - sy)
                if any(math.hypot(bx + sx / 2 - dx, by + sy / 2 - dy) < keep_from_doors + max(sx, sy) / 2
                       for (dx, dy), _, _ in self.doors):
                    continue
                self.cv.rect(bx, by, bx + sx, by + sy, OCC)


def rooms_world(rng, width, height, res, description, gaps_n=0, furnish=True, diagonals=0, **kw):
    r = Rooms(rng, width, height, res, **kw)
    r.split(r.outer, r.outer, width - r.outer, height - r.outer)
    r.place_doors()
    gaps = []
    for _ in range(gaps_n):       # open image edges: lengths of outer wall left undrawn
        side = rng.choice("nsew")
        span = width if side in "ns" else height
        g = rng.uniform(1.0, min(4.0, span / 3))
        a = rng.uniform(0.5, span - 0.5 - g)
        gaps.append((side, a, a + g))
    r.draw(gaps)
    if furnish:
        r.furnish()
    for _ in range(diagonals):    # thin diagonal partitions with free ends, inside big rooms
        x0, y0, x1, y1 = max(r.rooms, key=lambda q: (q[2] - q[0]) * (q[3] - q[1]))
        a = rng.uniform(0.25, 0.4)
        r.cv.line(x0 + a * (x1 - x0), y0 + 0.8, x0 + (1 - a) * (x1 - x0) * 0.9, y1 - 1.0, OCC)
        r.rooms.remove((x0, y0, x1, y1))
    return r.cv, description


def clutter(rng, width, height, res=0.025, chairs=14, posts=40, tables=4):
    """A room of chair legs (4 legs 0.42-0.48 m apart: gaps about as wide as the robot), 5-10 cm
    posts and leg-only tables the robot's lidar sees under."""
    cv = Canvas(width, height, res, margin=0.3)
    t = 0.1
    cv.rect(0, 0, width, height, FREE)
    for x0, y0, x1, y1 in ((0, 0, width, t), (0, height - t, width, height), (0, 0, t, height),
                           (width - t, 0, width, height)):
        cv.rect(x0, y0, x1, y1, OCC)
    keep = []                             # keep-out circles so the field stays passable

    def spot(r):
        for _ in range(200):
            x, y = rng.uniform(0.6, width - 0.6), rng.uniform(0.6, height - 0.6)
            if all(math.hypot(x - a, y - b) > r + rb for a, b, rb in keep):
                keep.append((x, y, r))
                return x, y
        return None

    def leg(x, y, s):
        if rng.random() < 0.5:
            cv.rect(x - s / 2, y - s / 2, x + s / 2, y + s / 2, OCC)
        else:
            cv.disc(x, y, s / 2, OCC)

    for _ in range(tables):
        p = spot(1.0)
        if p:
            for dx in (-0.6, 0.6):
                for dy in (-0.35, 0.35):
                    leg(p[0] + dx, p[1] + dy, 0.06)
    for _ in range(chairs):
        p = spot(0.55)
        if p:
            d = rng.uniform(0.42, 0.48) / 2
            a = rng.uniform(0, math.pi / 2)
            for k in range(4):
                ang = a + k * math.pi / 2 + math.pi / 4
                leg(p[0] + d * math.sqrt(2) * math.cos(ang), p[1] + d * math.sqrt(2) * math.sin(ang),
                    rng.uniform(0.04, 0.06))
    for _ in range(posts):
        p = spot(0.3)
        if p:
            leg(p[0], p[1], rng.uniform(0.05, 0.10))
    return cv, "clutter field: chair legs, 5-10 cm posts, leg-only tables"


def corridor(rng, width, height, res=0.05, cw=(1.3, 1.8), rooms=5):
    """One long winding corridor (boustrophedon with seeded run lengths), small rooms off it."""
    cv = Canvas(width, height, res, margin=0.3)
    w = rng.uniform(*cw)
    y = 1.0
    x = 1.0
    legs = []
    going_right = True
    while y + w < height - 1.0:
        x_end = rng.uniform(width - 3.0, width - 1.0) if going_right else rng.uniform(1.0, 3.0)
        legs.append((min(x, x_end), y, max(x, x_end) + w, y + w))
        y_next = y + rng.uniform(3.0, 4.0)
        if y_next + w >= height - 1.0:
            break
        legs.append((x_end, y, x_end + w, y_next + w))     # the bend
        x, y = x_end, y_next
        going_right = not going_right
    for x0, y0, x1, y1 in legs:
        cv.rect(x0, y0, x1, y1, FREE)
    # rooms hanging off the horizontal runs, joined by a 0.9 m door
    placed = 0
    for _ in range(60):
        if placed >= rooms:
            break
        x0, y0, x1, y1 = legs[2 * rng.randrange((len(legs) + 1) // 2)]
        rx = rng.uniform(x0 + 0.5, x1 - 3.0)
        above = rng.random() < 0.5
        ry0, ry1 = (y1 + 0.15, y1 + 2.2) if above else (y0 - 2.2, y0 - 0.15)
        if ry0 < 0.3 or ry1 > height - 0.3:
            continue
        # the room and 0.3 m round it must be solid so far, except on the corridor's side
        by0, by1 = (ry0 + 0.05, ry1 + 0.3) if above else (ry0 - 0.3, ry1 - 0.05)
        box = cv.img[cv.px(0, by0)[1]:cv.px(0, by1)[1], cv.px(rx - 0.3, 0)[0]:cv.px(rx + 2.8, 0)[0]]
        if (box == FREE).any():
            continue
        cv.rect(rx, ry0, rx + 2.5, ry1, FREE)
        d = rng.uniform(rx + 0.3, rx + 2.5 - 1.2)
        if above:
            cv.rect(d, y1 - 0.05, d + 0.9, ry0 + 0.05, FREE)
        else:
            cv.rect(d, ry1 - 0.05, d + 0.9, y0 + 0.05, FREE)
        placed += 1
    cv.wall_round_free(max(1, int(round(0.1 / res))))
    return cv, "long winding corridor (%.2f m wide) with %d small rooms off it" % (w, placed)


def corridor_rooms(rng, width, depth_s, depth_n, cw, per_side, doors, jitter=0.25, res=0.05, wall=0.12,
                   furnish=True):
    """Offices: a corridor along x, `per_side` rooms on both sides of seeded widths (+-jitter of the
    mean), one door each onto the corridor."""
    H = depth_s + cw + depth_n
    cv = Canvas(width, H, res, margin=0.3)
    t = wall
    cv.rect(0, 0, width, H, FREE)
    for x0, y0, x1, y1 in ((0, 0, width, t), (0, H - t, width, H), (0, 0, t, H), (width - t, 0, width, H)):
        cv.rect(x0, y0, x1, y1, OCC)
    ys, yn = depth_s, depth_s + cw
    cv.rect(0, ys - t / 2, width, ys + t / 2, OCC)
    cv.rect(0, yn - t / 2, width, yn + t / 2, OCC)
    count = 0
    for y_wall, y0, y1 in ((ys, 0, ys), (yn, yn, H)):
        widths = [rng.uniform(1 - jitter, 1 + jitter) for _ in range(per_side)]
        edges = [0.0]
        for wd in widths:
            edges.append(edges[-1] + wd * width / sum(widths))
        edges[-1] = width
        for a, b in zip(edges, edges[1:]):
            if a > 0:
                cv.rect(a - t / 2, y0, a + t / 2, y1, OCC)
            dw = rng.uniform(*doors)
            dc = rng.uniform(a + t + dw / 2 + 0.1, b - t - dw / 2 - 0.1)
            cv.rect(dc - dw / 2, y_wall - t, dc + dw / 2, y_wall + t, FREE)
            if furnish and rng.random() < 0.8:       # a desk at the far wall, away from the door
                sx = min(1.4, b - a - 0.6)
                bx = rng.uniform(a + t / 2 + 0.05, b - t / 2 - 0.05 - sx)
                if y0 == 0:
                    cv.rect(bx, t + 0.05, bx + sx, t + 0.75, OCC)
                else:
                    cv.rect(bx, H - t - 0.75, bx + sx, H - t - 0.05, OCC)
            count += 1
    return cv, "offices: %.1f m corridor, %d rooms with %.1f-%.1f m doors" % (cw, count, doors[0], doors[1])


def hall(rng, width, height, res=0.05, pillars=8, tables=10):
    """An open hall wider than the lidar's range, pillars and a few tables."""
    cv = Canvas(width, height, res, margin=0.3)
    t = 0.15
    cv.rect(0, 0, width, height, FREE)
    for x0, y0, x1, y1 in ((0, 0, width, t), (0, height - t, width, height), (0, 0, t, height),
                           (width - t, 0, width, height)):
        cv.rect(x0, y0, x1, y1, OCC)
    for _ in range(pillars):
        x, y, s = rng.uniform(2, width - 2), rng.uniform(2, height - 2), rng.uniform(0.3, 0.6)
        cv.rect(x, y, x + s, y + s, OCC)
    for _ in range(tables):
        x, y = rng.uniform(1.5, width - 3), rng.uniform(1.5, height - 2)
        cv.rect(x, y, x + rng.uniform(0.8, 1.8), y + rng.uniform(0.6, 1.0), OCC)
    return cv, "open hall %.0f x %.0f m (wider than the 12 m lidar range), pillars, tables" % (width, height)


# ----------------------------------------------------------------------------------------------
# The corpus
# ----------------------------------------------------------------------------------------------
def corpus_specs():
    """(name, kind, fast, maker(rng)). Each world draws from its own Random(seed, name), so adding
    a world does not change the others."""
    R = rooms_world
    return [
        # fast subset: small, each explored in well under 90 s of wall time at speed 6-8
        ("cave_small", "cave", True, lambda g: cave(g, 8.0, 7.0, tunnels=3, pillars=1)),
        ("open_edge_small", "open_edge", True, lambda g: R(
            g, 9.0, 6.0, 0.05, "rooms reaching the image edge, two stretches of outer wall left open",
            gaps_n=2, margin=0.0, max_room=4.5, min_room=2.2)),
        ("edge_wall_small", "edge_wall", True, lambda g: R(
            g, 8.0, 6.0, 0.05, "outer wall on the image's outermost pixel (one pixel, no margin)",
            margin=0.0, outer_wall=0.05, max_room=4.5, min_room=2.2)),
        ("clutter_small", "clutter", True, lambda g: clutter(g, 8.0, 6.0, chairs=6, posts=18, tables=2)),
        ("doors_small", "doors", True, lambda g: R(
            g, 8.0, 7.0, 0.05, "rooms joined by 0.5-0.7 m doors (robot 0.354 m wide)",
            doors=(0.5, 0.7), max_room=4.5, min_room=2.5, furnish=False)),
        ("coarse_small", "coarse", True, lambda g: R(
            g, 10.0, 7.0, 0.1, "rooms at 0.1 m per pixel, walls one pixel thick", wall=0.1,
            max_room=5.0, min_room=2.5)),
        # the rest: 100-400 m2 each
        ("cave_a", "cave", False, lambda g: cave(g, 16.0, 16.0, tunnels=9, pillars=6)),
        ("cave_b", "cave", False, lambda g: cave(g, 14.0, 12.0, tunnels=10, pillars=6)),
        ("open_edge_a", "open_edge", False, lambda g: R(
            g, 18.0, 12.0, 0.05, "rooms reaching the image edge, three stretches of outer wall left open",
            gaps_n=3, margin=0.0)),
        ("edge_wall_a", "edge_wall", False, lambda g: R(
            g, 16.0, 12.0, 0.05, "outer wall on the image's two outermost pixels, no margin",
            margin=0.0, outer_wall=0.1)),
        ("fine_rooms", "fine", False, lambda g: R(
            g, 14.0, 10.0, 0.02, "rooms at 0.02 m per pixel", wall=0.1)),
        ("fine_cave", "fine", False, lambda g: cave(g, 10.0, 10.0, res=0.025, tunnels=5, pillars=3)),
        ("coarse_rooms", "coarse", False, lambda g: R(
            g, 22.0, 15.0, 0.1, "rooms at 0.1 m per pixel, walls one pixel thick", wall=0.1)),
        ("doors_a", "doors", False, lambda g: R(
            g, 16.0, 12.0, 0.05, "rooms joined by 0.5-0.7 m doors (robot 0.354 m wide)", doors=(0.5, 0.7),
            max_room=5.0)),
        ("clutter_a", "clutter", False, lambda g: clutter(g, 15.0, 11.0, chairs=24, posts=70, tables=6)),
        ("corridor_a", "corridor", False, lambda g: corridor(g, 26.0, 14.0, rooms=6)),
        ("corridor_b", "corridor", False, lambda g: corridor_rooms(
            g, 44.0, 3.5, 3.5, 1.4, 10, (0.7, 0.9), jitter=0.3, furnish=False)),
        ("thin_walls", "thin_walls", False, lambda g: R(
            g, 14.0, 12.0, 0.03, "walls one 0.03 m pixel thick, diagonal partitions", wall=0.03, diagonals=2)),
        ("hall_a", "hall", False, lambda g: hall(g, 28.0, 14.0)),
        ("hall_b", "hall", False, lambda g: hall(g, 20.0, 19.0, pillars=12, tables=6)),
        ("office_16a", "office", False, lambda g: corridor_rooms(
            g, 20.0, 9.0, 9.0, 2.0, 8, (0.8, 1.0), jitter=0.0)),
        ("office_16b", "office", False, lambda g: corridor_rooms(
            g, 20.0, 8.0, 9.5, 1.8, 8, (0.75, 0.95))),
        # large floors: 1000-2000 m2
        ("large_a", "large", False, lambda g: R(
            g, 40.0, 40.0, 0.05, "large floor: rooms by partition, 2 m corridors across blocks over 14 m",
            corridor_above=14.0, min_room=3.0, max_room=7.0)),
        ("large_b", "large", False, lambda g: R(
            g, 50.0, 30.0, 0.1, "large floor at 0.1 m: rooms and corridors, walls one pixel thick",
            wall=0.1, corridor_above=16.0, min_room=3.0, max_room=9.0)),
    ]


def write_world(cv, out, name, description):
    with open(os.path.join(out, name + ".pgm"), "wb") as f:
        f.write(b"P5\n# %s (explorer corpus world)\n%d %d\n255\n" % (name.encode(), cv.w, cv.h))
        f.write(np.flipud(cv.img).tobytes())
    with open(os.path.join(out, name + ".yaml"), "w") as f:
        f.write("# %s: %s (scripts/make_corpus.py)\n" % (name, description))
        f.write("image: %s.pgm\nresolution: %s\norigin: [%.3f, %.3f, 0.0]\n" % (name, repr(cv.res), *cv.origin))
        f.write("negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


def check_and_index(yaml_path, name, kind, fast, rng, rel_file, description):
    """Loads the world as the tools will (map_server rules), checks it, draws the starts."""
    grid, res, origin = load_truth(yaml_path)
    free_m2, reach_m2, main, starts = analyse(grid, res)
    where = "%s (%s)" % (name, yaml_path)
    if main is None or reach_m2 < 10.0:
        raise RuntimeError("%s: reachable area %.1f m2 is tiny (free %.1f m2)" % (where, reach_m2, free_m2))
    if kind not in ("real",) and reach_m2 < 0.6 * free_m2:
        raise RuntimeError("%s: only %.1f of %.1f m2 free is reachable" % (where, reach_m2, free_m2))
    if starts.sum() == 0:
        raise RuntimeError("%s: no cell with %.3f m clearance in the main component" % (where, START_CLEARANCE))
    h, w = grid.shape
    return {
        "name": name, "file": rel_file, "kind": kind, "fast": fast, "description": description,
        "size_px": [w, h], "size_m": [round(w * res, 2), round(h * res, 2)], "resolution": res,
        "free_m2": round(float(free_m2), 1), "reachable_m2": round(float(reach_m2), 1),
        "time_limit_s": time_limit(reach_m2),
        "starts": draw_starts(rng, starts, res, origin, STARTS_PER_WORLD),
    }


def write_index(out, seed, entries):
    with open(os.path.join(out, "corpus.yaml"), "w") as f:
        f.write("# Exploration corpus (scripts/make_corpus.py --seed %d): synthetic worlds of this folder and\n"
                "# the real maps of maps/. file: relative to this folder. starts: [x, y, yaw] drawn in the main\n"
                "# reachable component with clearance >= %.3f m. time_limit_s: sim time to give a run.\n"
                "# reachable_m2: free area under a %.3f m disc robot's reachable poses. fast: the quick subset.\n"
                % (seed, START_CLEARANCE, ROBOT_RADIUS))
        f.write("seed: %d\nrobot_radius: %s\nworlds:\n" % (seed, repr(ROBOT_RADIUS)))
        for e in entries:
            f.write("  - name: %s\n" % e["name"])
            for key in ("file", "kind", "fast", "description", "size_px", "size_m", "resolution", "free_m2",
                        "reachable_m2", "time_limit_s"):
                v = e[key]
                if isinstance(v, bool):
                    v = "true" if v else "false"
                elif isinstance(v, list):
                    v = "[%s]" % ", ".join(str(x) for x in v)
                elif key == "description":
                    v = '"%s"' % v.replace('"', "'")
                f.write("    %s: %s\n" % (key, v))
            f.write("    starts:\n")
            for x, y, yaw in e["starts"]:
                f.write("      - [%s, %s, %s]\n" % (repr(x), repr(y), repr(yaw)))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "maps", "corpus"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", default="", help="comma-separated world names (for a quick look)")
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    only = set(filter(None, a.only.split(",")))
    entries = []
    for name, kind, fast, make in corpus_specs():
        if only and name not in only:
            continue
        rng = random.Random("%d/%s" % (a.seed, name))
        cv, description = make(rng)
        write_world(cv, out, name, description)
        entries.append(check_and_index(os.path.join(out, name + ".yaml"), name, kind, fast, rng, name + ".yaml",
                                       description))
        e = entries[-1]
        print("[corpus] %-16s %-10s %4d x %4d px @ %.3f m  free %6.1f m2  reachable %6.1f m2  limit %5d s%s"
              % (name, kind, e["size_px"][0], e["size_px"][1], e["resolution"], e["free_m2"], e["reachable_m2"],
                 e["time_limit_s"], "  fast" if fast else ""), file=sys.stderr)
    maps = os.path.abspath(os.path.join(here, "..", "maps"))
    for name in REAL_MAPS:
        if only and name not in only:
            continue
        rng = random.Random("%d/%s" % (a.seed, name))
        path = os.path.join(maps, name + ".yaml")
        e = check_and_index(path, name, "real", False, rng, os.path.relpath(path, out),
                            "real map of maps/ (maps/README.md)")
        entries.append(e)
        print("[corpus] %-16s %-10s %4d x %4d px @ %.3f m  free %6.1f m2  reachable %6.1f m2  limit %5d s"
              % (name, "real", e["size_px"][0], e["size_px"][1], e["resolution"], e["free_m2"], e["reachable_m2"],
                 e["time_limit_s"]), file=sys.stderr)
    if not only:
        write_index(out, a.seed, entries)
        print("[corpus] wrote %d worlds and corpus.yaml to %s" % (len(entries), out), file=sys.stderr)


if __name__ == "__main__":
    main()
