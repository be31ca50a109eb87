#!/usr/bin/env python3
"""Splits every triangle of a binary little-endian PLY mesh into four (edge midpoints), LEVELS
times: the same surface with 4^LEVELS times the triangles, for diffloc's scale measurement
(issue 13, item 7). Reads vertex x, y, z (float) and faces as `list uchar int` (other face
properties are skipped); writes x, y, z and plain faces.

usage: scripts/subdivide_ply.py IN.ply OUT.ply LEVELS
"""
import struct
import sys

TYPES = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I",
         "float": "f", "double": "d", "int8": "b", "uint8": "B", "int32": "i", "uint32": "I",
         "float32": "f", "float64": "d"}


def read_ply(path):
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    if "format binary_little_endian 1.0" not in header:
        sys.exit(f"{path}: only binary little-endian PLY is supported")
    elements, current = [], None
    for line in header:
        words = line.split()
        if words[:1] == ["element"]:
            current = (words[1], int(words[2]), [])
            elements.append(current)
        elif words[:1] == ["property"]:
            current[2].append(words[1:])
    pos, vertices, faces = end, [], []
    for name, count, props in elements:
        for _ in range(count):
            row = []
            for p in props:
                if p[0] == "list":
                    n = struct.unpack_from("<" + TYPES[p[1]], data, pos)[0]
                    pos += struct.calcsize(TYPES[p[1]])
                    fmt = "<" + TYPES[p[2]] * n
                    row.append(struct.unpack_from(fmt, data, pos))
                    pos += struct.calcsize(fmt)
                else:
                    fmt = "<" + TYPES[p[0]]
                    row.append(struct.unpack_from(fmt, data, pos)[0])
                    pos += struct.calcsize(fmt)
            if name == "vertex":
                vertices.append(tuple(row[:3]))
            elif name == "face":
                f = row[0]
                for k in range(1, len(f) - 1):  # fan-triangulate polygons
                    faces.append((f[0], f[k], f[k + 1]))
    return vertices, faces


def subdivide(vertices, faces):
    midpoint = {}

    def mid(a, b):
        key = (a, b) if a < b else (b, a)
        if key not in midpoint:
            pa, pb = vertices[a], vertices[b]
            vertices.append(tuple((x + y) / 2 for x, y in zip(pa, pb)))
            midpoint[key] = len(vertices) - 1
        return midpoint[key]

    out = []
    for a, b, c in faces:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return vertices, out


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    vertices, faces = read_ply(sys.argv[1])
    for _ in range(int(sys.argv[3])):
        vertices, faces = subdivide(vertices, faces)
    with open(sys.argv[2], "wb") as f:
        f.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {len(vertices)}\n"
                 "property float x\nproperty float y\nproperty float z\n"
                 f"element face {len(faces)}\nproperty list uchar int vertex_indices\n"
                 "end_header\n").encode("ascii"))
        for v in vertices:
            f.write(struct.pack("<fff", *v))
        for t in faces:
            f.write(struct.pack("<Biii", 3, *t))
    print(f"{sys.argv[2]}: {len(vertices)} vertices, {len(faces)} triangles")


if __name__ == "__main__":
    main()
