#!/usr/bin/env python3
"""Writes the shipped simulator worlds: indoor.sdf, campus.sdf and the campus meshes.

Run from anywhere: python3 data/worlds/generate_worlds.py. The outputs are committed; this script
documents how they were made and regenerates them exactly. Units: metres, radians.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def f(v):
    return f"{v:.6g}"


def box(name, cx, cy, cz, sx, sy, sz, roll=0.0, pitch=0.0, yaw=0.0):
    return (f'    <model name="{name}"><static>true</static>'
            f'<pose>{f(cx)} {f(cy)} {f(cz)} {f(roll)} {f(pitch)} {f(yaw)}</pose>'
            f'<link name="link"><collision name="collision"><geometry>'
            f'<box><size>{f(sx)} {f(sy)} {f(sz)}</size></box></geometry></collision>'
            f'<visual name="visual"><geometry><box><size>{f(sx)} {f(sy)} {f(sz)}</size></box>'
            f'</geometry></visual></link></model>\n')


def aabb(name, x0, y0, z0, x1, y1, z1):
    return box(name, (x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2, x1 - x0, y1 - y0, z1 - z0)


def shape(name, x, y, z, geometry):
    return (f'    <model name="{name}"><static>true</static>'
            f'<pose>{f(x)} {f(y)} {f(z)} 0 0 0</pose><link name="link">'
            f'<collision name="collision"><geometry>{geometry}</geometry></collision>'
            f'<visual name="visual"><geometry>{geometry}</geometry></visual></link></model>\n')


def cylinder(r, length):
    return f"<cylinder><radius>{f(r)}</radius><length>{f(length)}</length></cylinder>"


def sphere(r):
    return f"<sphere><radius>{f(r)}</radius></sphere>"


def world(name, comment, models):
    return ('<?xml version="1.0"?>\n<!-- ' + comment + ' -->\n<sdf version="1.7">\n'
            f'  <world name="{name}">\n' + "".join(models) + "  </world>\n</sdf>\n")


# ---------------------------------------------------------------------------------------- indoor
WALL_T, WALL_H = 0.2, 2.5


def wall(name, a, b, doors=()):
    """Wall on the segment a-b (axis-aligned), with door gaps given along its length."""
    (x0, y0), (x1, y1) = a, b
    horizontal = y0 == y1
    lo, hi = (min(x0, x1), max(x0, x1)) if horizontal else (min(y0, y1), max(y0, y1))
    cuts, start = [], lo - WALL_T / 2
    for d0, d1 in sorted(doors):
        cuts.append((start, d0))
        start = d1
    cuts.append((start, hi + WALL_T / 2))
    out = []
    for i, (s, e) in enumerate(cuts):
        if e - s <= 1e-9:
            continue
        n = f"{name}_{i}" if len(cuts) > 1 else name
        if horizontal:
            out.append(aabb(n, s, y0 - WALL_T / 2, 0, e, y0 + WALL_T / 2, WALL_H))
        else:
            out.append(aabb(n, x0 - WALL_T / 2, s, 0, x0 + WALL_T / 2, e, WALL_H))
    return out


def table(name, cx, cy, sx, sy, height, top=0.04, leg=0.05):
    m = [aabb(name + "_top", cx - sx / 2, cy - sy / 2, height - top, cx + sx / 2, cy + sy / 2, height)]
    for i, (dx, dy) in enumerate([(-1, -1), (1, -1), (1, 1), (-1, 1)]):
        lx, ly = cx + dx * (sx / 2 - leg), cy + dy * (sy / 2 - leg)
        m.append(aabb(f"{name}_leg{i}", lx - leg / 2, ly - leg / 2, 0, lx + leg / 2, ly + leg / 2, height - top))
    return m


def indoor():
    m = [aabb("floor", -5.5, -9.0, -0.1, 17.5, 9.0, 0.0)]
    # Foyer x -5..1, y -4..4; the robot starts at its centre-right, the origin.
    m += wall("foyer_west", (-5, -4), (-5, 4))
    m += wall("foyer_north", (-5, 4), (1, 4))
    m += wall("foyer_south", (-5, -4), (1, -4))
    # x = 1: west wall of rooms A (north) and C (south); the corridor opens into the foyer.
    m += wall("west_north", (1, 1), (1, 8.5))
    m += wall("west_south", (1, -8.5), (1, -1))
    m += wall("outer_north", (1, 8.5), (17, 8.5))
    m += wall("outer_south", (1, -8.5), (17, -8.5))
    m += wall("outer_east", (17, -8.5), (17, 8.5))
    # Corridor y -1..1 from the foyer to x = 17, one door into each room.
    m += wall("corridor_north", (1, 1), (17, 1), doors=[(4, 5), (12, 13)])
    m += wall("corridor_south", (1, -1), (17, -1), doors=[(4, 5), (12, 13)])
    # Upper rooms A | B share a door; lower rooms C | D do not.
    m += wall("divider_north", (9, 1), (9, 8.5), doors=[(4.5, 5.5)])
    m += wall("divider_south", (9, -8.5), (9, -1))
    # Furniture. The foyer table (top at 0.76 m) is high enough for the laser to see under.
    m += table("foyer_table", -2.5, 2.0, 1.6, 0.8, 0.76)
    m.append(aabb("foyer_bench", -4.7, -3.6, 0, -4.1, -2.1, 0.45))
    m += table("desk_a", 6.0, 7.4, 1.4, 0.7, 0.75)
    m.append(aabb("cabinet_a", 1.3, 7.9, 0, 2.1, 8.3, 1.8))
    m.append(aabb("shelf_b", 16.3, 4.0, 0, 16.8, 6.0, 2.0))
    m.append(shape("round_table_b_foot", 13.0, 5.0, 0.36, cylinder(0.05, 0.72)))
    m.append(shape("round_table_b_top", 13.0, 5.0, 0.735, cylinder(0.5, 0.03)))
    m.append(aabb("crate_c", 2.5, -6.5, 0, 3.5, -5.5, 1.0))
    m.append(aabb("stool_c", 5.8, -4.2, 0, 6.25, -3.75, 0.45))
    m.append(aabb("sofa_d", 13.0, -8.2, 0, 15.0, -7.4, 0.8))
    m.append(shape("ball_d", 11.0, -5.0, 0.3, sphere(0.3)))
    return world("indoor", "strata indoor world (the paper's): a foyer at the origin, a corridor east "
                 "with four rooms, the upper two sharing a door, the lower two not; 22 x 17 m, walls 2.5 m.",
                 m)


# ---------------------------------------------------------------------------------------- campus
PIT = (10.0, -16.0, 16.0, -10.0)         # x0, y0, x1, y1; 2 m deep
FLAT = [(-4, -4, 4, 4), PIT, (-17.5, 0, -12.5, 24), (2, 17, 12, 25), (18, -3, 26, 3)]


def ground_height(x, y):
    h = 0.12 * math.sin(2 * math.pi * x / 17) * math.cos(2 * math.pi * y / 13) + \
        0.06 * math.sin(2 * math.pi * (x + y) / 9)
    w = 1.0
    for x0, y0, x1, y1 in FLAT:  # flat at feature sites, full unevenness 2 m away
        dx = max(x0 - x, 0, x - x1)
        dy = max(y0 - y, 0, y - y1)
        w = min(w, min(1.0, math.hypot(dx, dy) / 2.0))
    return h * w


def write_ground_obj(path, half=30, step=1.0):
    n = int(2 * half / step) + 1
    lines = ["# strata campus ground: 60 x 60 m, 1 m grid, gently uneven, with a hole for the pit\n"]
    for j in range(n):
        for i in range(n):
            x, y = -half + i * step, -half + j * step
            lines.append(f"v {f(x)} {f(y)} {ground_height(x, y):.5f}\n")
    for j in range(n - 1):
        for i in range(n - 1):
            x, y = -half + (i + 0.5) * step, -half + (j + 0.5) * step
            if PIT[0] < x < PIT[2] and PIT[1] < y < PIT[3]:
                continue
            a = j * n + i + 1
            b, c, d = a + 1, a + n + 1, a + n
            lines.append(f"f {a} {b} {c}\nf {a} {c} {d}\n")  # counter-clockwise from above
    with open(path, "w") as fh:
        fh.writelines(lines)


def write_roof_stl(path, sx, sy, rise):
    """A gable roof: triangular prism, ridge along x, base centred at the origin."""
    hx, hy = sx / 2, sy / 2
    a, b, c = (-hx, -hy, 0), (-hx, hy, 0), (-hx, 0, rise)
    d, e, g = (hx, -hy, 0), (hx, hy, 0), (hx, 0, rise)
    tris = [(a, c, b), (d, e, g),          # gable ends
            (a, d, g), (a, g, c),          # south slope
            (b, c, g), (b, g, e),          # north slope
            (a, b, e), (a, e, d)]          # underside
    out = ["solid roof\n"]
    for t in tris:
        u = [t[1][k] - t[0][k] for k in range(3)]
        v = [t[2][k] - t[0][k] for k in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        ln = math.sqrt(sum(x * x for x in n))
        out.append(f"facet normal {' '.join(f(x / ln) for x in n)}\n outer loop\n")
        out += [f"  vertex {' '.join(f(x) for x in p)}\n" for p in t]
        out.append(" endloop\nendfacet\n")
    out.append("endsolid roof\n")
    with open(path, "w") as fh:
        fh.writelines(out)


def ramp(name, x, y0, y1, z0, z1, width, t=0.2):
    """A ramp along y from (y0, z0) to (y1, z1), top surface exact, thickness t below it."""
    length = math.hypot(y1 - y0, z1 - z0)
    ang = math.atan2(z1 - z0, y1 - y0)
    cy = (y0 + y1) / 2 + t / 2 * math.sin(ang)
    cz = (z0 + z1) / 2 - t / 2 * math.cos(ang)
    return box(name, x, cy, cz, width, length, t, roll=ang)


def campus():
    m = [shape("ground", 0, 0, 0, "<mesh><uri>meshes/campus_ground.obj</uri></mesh>")]
    # Buildings (from 1 m below ground so that they meet the uneven ground everywhere).
    # (-20, -20) and (20, 20) stay open ground: the planning acceptance run goes between them.
    m.append(aabb("building_west", -28, -11, -1, -18, -3, 9))
    m.append(aabb("building_north", 14, 23, -1, 28, 29, 12))
    m.append(aabb("building_south", -9, -27, -1, -1, -17, 6))
    # House with a pitched roof (STL): walls 8 x 6 x 3 m, roof ridge 2 m above them.
    m.append(aabb("house_walls", 18, -3, 0, 26, 3, 3))
    m.append(shape("house_roof", 22, 0, 3, "<mesh><uri>meshes/house_roof.stl</uri></mesh>"))
    # Abysm: a 6 x 6 m pit, 2 m deep, vertical walls, in a hole of the ground mesh.
    x0, y0, x1, y1 = PIT
    m.append(aabb("abysm_floor", x0, y0, -2.2, x1, y1, -2.0))
    m.append(aabb("abysm_wall_w", x0, y0, -2.0, x0 + 0.2, y1, 0))
    m.append(aabb("abysm_wall_e", x1 - 0.2, y0, -2.0, x1, y1, 0))
    m.append(aabb("abysm_wall_s", x0 + 0.2, y0, -2.0, x1 - 0.2, y0 + 0.2, 0))
    m.append(aabb("abysm_wall_n", x0 + 0.2, y1 - 0.2, -2.0, x1 - 0.2, y1, 0))
    # Bridge along y at x = -15: ramps (14 degrees), a 1.5 m high deck, and a 4 m wide passage
    # along x under it between two abutments.
    m.append(ramp("bridge_ramp_south", -15, 2, 8, 0, 1.5, 3))
    m.append(aabb("bridge_deck", -16.5, 8, 1.3, -13.5, 16, 1.5))
    m.append(aabb("bridge_abutment_south", -16.5, 8, -0.5, -13.5, 10, 1.3))
    m.append(aabb("bridge_abutment_north", -16.5, 14, -0.5, -13.5, 16, 1.3))
    m.append(ramp("bridge_ramp_north", -15, 16, 22, 1.5, 0, 3))
    # A slope too steep to climb (35 degrees) up to a plateau.
    ang = math.radians(35)
    run, rise = 5.0, 5.0 * math.tan(ang)
    length, t = math.hypot(run, rise), 0.2
    cx = 3 + run / 2 + t / 2 * math.sin(ang)
    cz = rise / 2 - t / 2 * math.cos(ang)
    m.append(box("steep_slope", cx, 21, cz, length, 6, t, pitch=-ang))
    m.append(aabb("plateau", 8, 18, -0.5, 11, 24, rise))
    # Street lamps along y = -6 and trees.
    for i, x in enumerate([-20, -10, 0, 10, 20]):
        m.append(shape(f"lamp_{i}_pole", x, -6, 2.0, cylinder(0.08, 4.0)))
        m.append(shape(f"lamp_{i}_head", x, -6, 4.1, sphere(0.25)))
    trees = [(-8, 8), (-6, 12), (6, 8), (10, 4), (-10, -8), (5, -12), (-22, 5), (25, -12), (-25, 25), (0, 27)]
    for i, (x, y) in enumerate(trees):
        z = ground_height(x, y)
        m.append(shape(f"tree_{i}_trunk", x, y, z + 1.25 - 0.3, cylinder(0.15, 2.5 + 0.6)))
        m.append(shape(f"tree_{i}_crown", x, y, z + 3.3, sphere(1.2)))
    return world("campus", "strata campus world: 60 x 60 m of gently uneven ground with three "
                 "buildings, a house with a pitched roof, street lamps, trees, an abysm 2 m deep, "
                 "a bridge with ramps and a passage under it, and a slope too steep to climb; the "
                 "robot starts at the origin on open ground.", m)


if __name__ == "__main__":
    with open(os.path.join(HERE, "indoor.sdf"), "w") as fh:
        fh.write(indoor())
    os.makedirs(os.path.join(HERE, "meshes"), exist_ok=True)
    write_ground_obj(os.path.join(HERE, "meshes", "campus_ground.obj"))
    write_roof_stl(os.path.join(HERE, "meshes", "house_roof.stl"), 8.8, 6.8, 2.0)
    with open(os.path.join(HERE, "campus.sdf"), "w") as fh:
        fh.write(campus())
