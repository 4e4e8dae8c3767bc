#!/usr/bin/env python3
"""Writes textured_crate.gltf and textured_crate.png next to this script (standard library only).

The crate is a 0.4 m cube centred at the origin, glTF y-up, with one uv square per face that
shows the whole 32x32 texture: a dark frame, light planks with darker seams and a diagonal brace.
"""
import base64
import json
import os
import struct
import zlib

EDGE = 0.4
SIZE = 32
FRAME = (92, 58, 30)
PLANK = (200, 154, 96)
SEAM = (140, 100, 58)


def texel(x, y):
    """Colour of texel (x, y), y = 0 at the top row."""
    if x < 3 or x >= SIZE - 3 or y < 3 or y >= SIZE - 3 or abs(x - y) <= 1:
        return FRAME
    if y % 8 == 7:
        return SEAM
    return PLANK


def png_bytes():
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    rows = b"".join(b"\x00" + bytes(c for x in range(SIZE) for c in texel(x, y))
                    for y in range(SIZE))
    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0)  # 8-bit RGB
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9))
            + chunk(b"IEND", b""))


def cube():
    """24 vertices (4 per face) and 36 indices, counter-clockwise seen from outside."""
    h = EDGE / 2
    positions, uvs, indices = [], [], []
    # (outward axis, u axis, v axis) with u x v = outward.
    faces = [((1, 0, 0), (0, 1, 0), (0, 0, 1)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (0, 0, 1), (1, 0, 0)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (0, 1, 0), (1, 0, 0))]
    for n, u, v in faces:
        base = len(positions)
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            positions.append(tuple(h * (n[i] + su * u[i] + sv * v[i]) for i in range(3)))
            uvs.append((0.5 + 0.5 * su, 0.5 - 0.5 * sv))
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, uvs, indices


def gltf(positions, uvs, indices):
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    tex = b"".join(struct.pack("<2f", *t) for t in uvs)
    idx = b"".join(struct.pack("<H", i) for i in indices)
    blob = pos + tex + idx
    views = [(0, len(pos), 34962), (len(pos), len(tex), 34962), (len(pos) + len(tex), len(idx), 34963)]
    return {
        "asset": {"version": "2.0", "generator": "kinsim make_textured_crate.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "crate", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [{"name": "wood", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}, "metallicFactor": 0.0, "roughnessFactor": 0.9}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9729}],
        "images": [{"uri": "textured_crate.png"}],
        "buffers": [{"byteLength": len(blob), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n, "target": t}
                        for o, n, t in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [-EDGE / 2] * 3, "max": [EDGE / 2] * 3},
            {"bufferView": 1, "componentType": 5126, "count": len(uvs), "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        ],
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "textured_crate.png"), "wb") as f:
        f.write(png_bytes())
    with open(os.path.join(here, "textured_crate.gltf"), "w") as f:
        json.dump(gltf(*cube()), f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
