#!/usr/bin/env python3
"""Writes the meshes bench/import.sh reads: the glmark2 bunny (or any OBJ of triangles, such as
an OFF of libcgal-demo converted by the caller) subdivided until it has at least the triangles
asked for, cut to exactly that many, and written as a binary little-endian PLY and as an OBJ,
with a scene that renders it (800x600, one light, shadows). Nothing here is committed: every
file goes where the caller says (bench/results/import/).

  make_meshes.py SOURCE.obj OUT_DIR COUNT...      e.g.  bunny.obj bench/results/import 70000 832000

Subdivision: every triangle is cut into k x k triangles, its edges' points shared with its
neighbours (each edge is cut once, from its lower vertex number to its higher), so the mesh
stays closed and has about as many vertices per triangle (one half) as the bunny itself.
"""
import json, os, struct, sys


def read_obj(path):
    vs, fs = [], []
    for line in open(path):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            vs.append(tuple(float(x) for x in w[1:4]))
        elif w[0] == "f":
            idx = [int(c.split("/")[0]) - 1 for c in w[1:]]
            for i in range(1, len(idx) - 1):
                fs.append((idx[0], idx[i], idx[i + 1]))
    return vs, fs


def subdivide(vs, fs, k):
    """k x k triangles for each one; returns new vertices and faces."""
    if k == 1:
        return list(vs), list(fs)
    out_v = list(vs)
    edge_points = {}  # (a, b) with a < b -> the k - 1 point numbers from a to b

    def edge(a, b):
        key = (a, b) if a < b else (b, a)
        pts = edge_points.get(key)
        if pts is None:
            pa, pb = vs[key[0]], vs[key[1]]
            pts = []
            for i in range(1, k):
                t = i / k
                out_v.append(tuple(pa[c] + (pb[c] - pa[c]) * t for c in range(3)))
                pts.append(len(out_v) - 1)
            edge_points[key] = pts
        return pts if a < b else pts[::-1]

    out_f = []
    for a, b, c in fs:
        pa, pb, pc = vs[a], vs[b], vs[c]
        ab, ac, bc = edge(a, b), edge(a, c), edge(b, c)
        # grid[i][j]: the point a + i/k (b - a) + j/k (c - a), i + j <= k.
        grid = [[0] * (k + 1 - i) for i in range(k + 1)]
        for i in range(k + 1):
            for j in range(k + 1 - i):
                if i == 0 and j == 0:
                    p = a
                elif i == k:
                    p = b
                elif j == k:
                    p = c
                elif j == 0:
                    p = ab[i - 1]
                elif i == 0:
                    p = ac[j - 1]
                elif i + j == k:
                    p = bc[j - 1]
                else:
                    out_v.append(tuple(pa[q] + (pb[q] - pa[q]) * i / k + (pc[q] - pa[q]) * j / k
                                       for q in range(3)))
                    p = len(out_v) - 1
                grid[i][j] = p
        for i in range(k):
            for j in range(k - i):
                out_f.append((grid[i][j], grid[i + 1][j], grid[i][j + 1]))
                if i + j + 1 < k:
                    out_f.append((grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]))
    return out_v, out_f


def cut(vs, fs, count):
    """The first `count` faces, and only the vertices they use, numbered in order of use."""
    fs = fs[:count]
    number = {}
    out_v = []
    out_f = []
    for f in fs:
        g = []
        for v in f:
            n = number.get(v)
            if n is None:
                n = number[v] = len(out_v)
                out_v.append(vs[v])
            g.append(n)
        out_f.append(tuple(g))
    return out_v, out_f


def write_ply(path, vs, fs):
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
            "property float x\nproperty float y\nproperty float z\n"
            "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
            % (len(vs), len(fs))).encode()
    with open(path, "wb") as out:
        out.write(head)
        out.write(b"".join(struct.pack("<3f", *v) for v in vs))
        face = struct.Struct("<B3i")
        out.write(b"".join(face.pack(3, *f) for f in fs))


def write_obj(path, vs, fs):
    with open(path, "w") as out:
        out.write("".join("v %.6f %.6f %.6f\n" % v for v in vs))
        out.write("".join("f %d %d %d\n" % (f[0] + 1, f[1] + 1, f[2] + 1) for f in fs))


def write_scene(path, mesh_name, vs):
    lo = [min(v[c] for v in vs) for c in range(3)]
    hi = [max(v[c] for v in vs) for c in range(3)]
    mid = [(lo[c] + hi[c]) / 2 for c in range(3)]
    size = max(hi[c] - lo[c] for c in range(3))
    scene = {
        "format": "raystep-scene", "version": 1,
        "camera": {"position": [mid[0], mid[1] + 0.3 * size, mid[2] + 1.6 * size],
                   "look_at": mid, "up": [0, 1, 0], "width": 800, "height": 600},
        "lights": [{"type": "omni", "position": [mid[0] + size, mid[1] + 2 * size,
                                                 mid[2] + 2 * size]}],
        "materials": [{"name": "m", "color": [0.85, 0.75, 0.6]}],
        "objects": [{"name": "mesh", "material": "m", "mesh": {"file": mesh_name}}],
    }
    json.dump(scene, open(path, "w"), indent=1)


def main():
    source, out_dir, counts = sys.argv[1], sys.argv[2], [int(c) for c in sys.argv[3:]]
    os.makedirs(out_dir, exist_ok=True)
    base = os.path.splitext(os.path.basename(source))[0]
    vs, fs = read_obj(source)
    cache = {}
    for count in counts:
        stem = os.path.join(out_dir, "%s-%d" % (base, count))
        if all(os.path.exists(stem + e) for e in (".ply", ".obj", "-ply.json", "-obj.json")):
            continue
        k = 1
        while len(fs) * k * k < count:
            k += 1
        if k not in cache:
            cache.clear()
            cache[k] = subdivide(vs, fs, k)
        if len(cache[k][1]) < count:
            sys.exit("make_meshes.py: %s has only %d triangles" % (source, len(cache[k][1])))
        cv, cf = cut(*cache[k], count)
        write_ply(stem + ".ply", cv, cf)
        write_obj(stem + ".obj", cv, cf)
        for ext in ("ply", "obj"):
            write_scene("%s-%s.json" % (stem, ext), os.path.basename(stem) + "." + ext, cv)
        print("  %s: %d triangles, %d vertices (k = %d)" % (stem, len(cf), len(cv), k))


main()
