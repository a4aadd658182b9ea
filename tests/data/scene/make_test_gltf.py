#!/usr/bin/env python3
"""Writes the hand-made glTF test files in this folder (run it from anywhere; output is deterministic).

hierarchy.gltf: TRS, matrix and mirroring (scale -1) nodes over two meshes, one buffer embedded
as a base64 data URI. The test checks vertex positions against transforms worked out by hand.
cube_no_normals.gltf: a unit cube with 8 shared vertices, 12 triangles and no NORMAL, so the
loader must compute flat normals (one per face).
"""
import base64, json, math, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))


class Buffer:
    def __init__(self):
        self.data = bytearray()
        self.views = []

    def add(self, raw):
        while len(self.data) % 4:
            self.data += b"\0"
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw)})
        self.data += raw
        return len(self.views) - 1

    def uri(self):
        return "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode()


def floats(values):
    return struct.pack("<%df" % len(values), *values)


def write(name, doc):
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def hierarchy():
    b = Buffer()
    acc = []

    def accessor(view, ctype, count, typ, **extra):
        acc.append(dict(bufferView=view, componentType=ctype, count=count, type=typ, **extra))
        return len(acc) - 1

    # mesh 0, primitive 0: one triangle, normals given, UNSIGNED_BYTE indices.
    tri = [0, 0, 0, 1, 0, 0, 0, 1, 0]
    p0 = accessor(b.add(floats(tri)), 5126, 3, "VEC3", min=[0, 0, 0], max=[1, 1, 0])
    n0 = accessor(b.add(floats([0, 0, 1] * 3)), 5126, 3, "VEC3")
    i0 = accessor(b.add(bytes([0, 1, 2])), 5121, 3, "SCALAR")
    # mesh 0, primitive 1: two triangles, no indices, no normals (a unit square at z = 0.5).
    sq = [0, 0, .5, 1, 0, .5, 1, 1, .5, 0, 0, .5, 1, 1, .5, 0, 1, .5]
    p1 = accessor(b.add(floats(sq)), 5126, 6, "VEC3", min=[0, 0, .5], max=[1, 1, .5])
    # mesh 1: a square in the xz plane facing +y, UNSIGNED_INT indices, no normals.
    flat = [0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0, 1]
    p2 = accessor(b.add(floats(flat)), 5126, 4, "VEC3", min=[0, 0, 0], max=[1, 0, 1])
    i2 = accessor(b.add(struct.pack("<6I", 0, 2, 1, 0, 3, 2)), 5125, 6, "SCALAR")

    s45 = math.sqrt(0.5)
    doc = {
        "asset": {"version": "2.0", "generator": "cavern tests/data/scene/make_test_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 4]}],
        "nodes": [
            {"name": "root", "translation": [1, 2, 3], "rotation": [0, 0, s45, s45], "scale": [2, 2, 2],
             "mesh": 0, "children": [1, 3]},
            # Column-major: rotate 90 degrees about x, then translate 0.5 along x.
            {"name": "matrixChild", "matrix": [1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0.5, 0, 0, 1],
             "mesh": 1, "children": [2]},
            {"name": "mirrorChild", "scale": [-1, 1, 1], "mesh": 0},
            {"name": "leaf", "translation": [0, 0, 5], "mesh": 1},
            {"name": "secondRoot", "translation": [10, 0, 0], "rotation": [0, 1, 0, 0], "mesh": 1},
        ],
        "meshes": [
            {"name": "triAndSquare", "primitives": [
                {"attributes": {"POSITION": p0, "NORMAL": n0}, "indices": i0, "material": 0},
                {"attributes": {"POSITION": p1}, "mode": 4}]},
            {"name": "flatSquare", "primitives": [{"attributes": {"POSITION": p2}, "indices": i2}]},
        ],
        "materials": [{"name": "halfRed", "pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]},
                       "doubleSided": True,
                       "extensions": {"KHR_materials_unlit": {}}}],
        "extensionsUsed": ["KHR_materials_unlit"],
        "accessors": acc,
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.data), "uri": b.uri()}],
    }
    write("hierarchy.gltf", doc)


def cube():
    pos = []
    for v in range(8):
        pos += [(v & 1) - 0.5, ((v >> 1) & 1) - 0.5, ((v >> 2) & 1) - 0.5]
    tris = []
    for axis in range(3):
        for side in (0, 1):
            corners = [v for v in range(8) if ((v >> axis) & 1) == side]
            normal = [0, 0, 0]
            normal[axis] = 1 if side else -1
            # order the four corners counter-clockwise seen from outside
            u, w = [a for a in range(3) if a != axis]
            c = [(pos[3 * v + u], pos[3 * v + w], v) for v in corners]
            c.sort(key=lambda t: math.atan2(t[1], t[0]))
            quad = [t[2] for t in c]
            def cross(a, b2):
                return [a[1] * b2[2] - a[2] * b2[1], a[2] * b2[0] - a[0] * b2[2], a[0] * b2[1] - a[1] * b2[0]]
            P = lambda v: pos[3 * v:3 * v + 3]
            e1 = [P(quad[1])[k] - P(quad[0])[k] for k in range(3)]
            e2 = [P(quad[2])[k] - P(quad[0])[k] for k in range(3)]
            if sum(x * y for x, y in zip(cross(e1, e2), normal)) < 0:
                quad.reverse()
            tris += [quad[0], quad[1], quad[2], quad[0], quad[2], quad[3]]
    b = Buffer()
    pv = b.add(floats(pos))
    iv = b.add(struct.pack("<%dH" % len(tris), *tris))
    doc = {
        "asset": {"version": "2.0", "generator": "cavern tests/data/scene/make_test_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "cube", "mesh": 0}],
        "meshes": [{"name": "cube", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": pv, "componentType": 5126, "count": 8, "type": "VEC3",
             "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
            {"bufferView": iv, "componentType": 5123, "count": len(tris), "type": "SCALAR"},
        ],
        "bufferViews": b.views,
        "buffers": [{"byteLength": len(b.data), "uri": b.uri()}],
    }
    write("cube_no_normals.gltf", doc)


if __name__ == "__main__":
    hierarchy()
    cube()
