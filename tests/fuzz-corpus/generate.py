#!/usr/bin/env python3
"""Writes the hostile model files of this folder: one subfolder per reader (obj, ply, off, stl, gltf,
glb), each file crafted to break a reader that trusts its input (wrapping sizes, lying counts, deep
nesting, exponential instancing, paths outside the model's folder, control bytes). They are the seed
corpus of the fuzz targets and the inputs of tests/mesh/load_hostile_test.cpp, which states what each
one must produce. Run it from anywhere; it rewrites the files in place (deterministic output)."""

import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(reader, name, data):
    os.makedirs(os.path.join(HERE, reader), exist_ok=True)
    if isinstance(data, str):
        data = data.encode("latin-1")
    with open(os.path.join(HERE, reader, name), "wb") as f:
        f.write(data)


TRIANGLE_V = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"


def obj_files():
    write("obj", "face_100k_corners.obj", TRIANGLE_V + "f" + " 1 2 3" * 33334 + "\n")
    # A saw blade of 5,000 corners: simple but not convex (above the corner limit of ear clipping).
    teeth = 1666
    corners = [(0.0, -1.0), (2.0 * teeth, -1.0)]
    for i in reversed(range(teeth)):
        corners += [(2.0 * i + 2.0, 0.0), (2.0 * i + 1.5, 10.0), (2.0 * i + 1.0, 0.0)]
    text = "".join("v %g %g 0\n" % p for p in corners)
    text += "f " + " ".join(str(i + 1) for i in range(len(corners))) + "\n"
    write("obj", "comb_5000_corners.obj", text)
    write("obj", "control_bytes.obj", "v 0 0 \x1b[31mred\r\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    write("obj", "invalid_utf8.obj", "v 0 0 \xff\xfe\xc0\xaf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    write("obj", "corner_texcoord_missing.obj", TRIANGLE_V + "vt 0 0\nf 1/1 2/2 3/1\n")
    write("obj", "corner_normal_missing.obj", TRIANGLE_V + "vn 0 0 1\nf 1//1 2//1 3//9\n")
    write("obj", "corner_too_many_slashes.obj", TRIANGLE_V + "f 1/1/1/1 2 3\n")
    write("obj", "index_overflow.obj", TRIANGLE_V + "f 1 2 99999999999999999999\n")


def ply_files():
    head = "ply\nformat ascii 1.0\n"
    vertices = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    rows = "0 0 0\n1 0 0\n0 1 0\n"
    write("ply", "two_face_elements_one_object.ply",
          head + vertices + "element face 1\nproperty list uchar int vertex_indices\n"
          "element face 1\nproperty list uchar int vertex_indices\nproperty uchar object\nend_header\n"
          + rows + "3 0 1 2\n3 0 2 1 1\n")
    write("ply", "empty_element_1e18.ply",
          head + "element nothing 1000000000000000000\n" + vertices
          + "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + rows + "3 0 1 2\n")
    for name, value in (("inf", "inf"), ("nan", "nan"), ("1e300", "1e300")):
        write("ply", "float_index_%s.ply" % name,
              head + vertices + "element face 1\nproperty list uchar float vertex_indices\nend_header\n"
              + rows + "3 0 1 %s\n" % value)
    binary = ("ply\nformat binary_little_endian 1.0\n" + vertices
              + "element face 1\nproperty list uchar double vertex_indices\nend_header\n").encode()
    binary += struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\x03" + struct.pack("<3d", 0, 1, float("inf"))
    write("ply", "binary_float_index_inf.ply", binary)
    write("ply", "vertex_count_lies.ply",
          head + "element vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + rows + "3 0 1 2\n")


def off_files():
    write("off", "face_size_wraps.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n18446744073709551615 0 1 2\n")
    write("off", "face_size_huge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4294967299 0 1 2\n")
    write("off", "counts_lie.off", "OFF\n1000000000000 1000000000000 0\n0 0 0\n")


def stl_files():
    write("stl", "count_lies.stl", b"\0" * 80 + struct.pack("<I", 0xFFFFFFFF) + b"\0" * 50)
    write("stl", "control_bytes.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 \x07\x1b]0;x\x07\n"
          "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n")


def data_uri(raw):
    return "data:application/octet-stream;base64," + base64.b64encode(raw).decode()


TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def gltf(accessor=None, buffer=None, nodes=None, scenes=None, extra=None, mesh=True):
    """A one-triangle glTF whose parts can be replaced."""
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [buffer or {"byteLength": len(TRIANGLE), "uri": data_uri(TRIANGLE)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(TRIANGLE)}],
        "accessors": [accessor or {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}] if mesh else [],
        "nodes": nodes if nodes is not None else [{"mesh": 0}],
        "scenes": scenes or [{"nodes": [0]}],
        "scene": 0,
    }
    if extra:
        doc.update(extra)
    return json.dumps(doc, separators=(",", ":"))


def shared_levels(levels, mesh_on_leaf):
    # Node i has node i + 1 twice as a child: 2^levels paths to the leaf.
    nodes = [{"children": [i + 1, i + 1]} for i in range(levels)]
    nodes.append({"mesh": 0} if mesh_on_leaf else {})
    return nodes


def gltf_files():
    indices = struct.pack("<B", 0) + b"\0\0\0"
    values = struct.pack("<3f", 1, 2, 3)
    sparse_buffer = {"byteLength": 16, "uri": data_uri(indices + values)}

    def sparse_accessor(count):
        return {"componentType": 5126, "count": count, "type": "VEC3",
                "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5121},
                           "values": {"bufferView": 0, "byteOffset": 4}}}
    # count * 3 wraps to 2 in 64 bits.
    write("gltf", "sparse_count_wraps.gltf", gltf(sparse_accessor(6148914691236517206), sparse_buffer))
    write("gltf", "sparse_count_1e12.gltf", gltf(sparse_accessor(10 ** 12), sparse_buffer))
    write("gltf", "byte_offset_2_64_minus_8.gltf",
          gltf({"bufferView": 0, "byteOffset": 2 ** 64 - 8, "componentType": 5126, "count": 1, "type": "VEC3"}))
    write("gltf", "byte_offset_2_53.gltf",
          gltf({"bufferView": 0, "byteOffset": 2 ** 53, "componentType": 5126, "count": 1, "type": "VEC3"}))
    for name, count in (("1e12", 10 ** 12), ("2_61", 2 ** 61)):
        write("gltf", "count_lies_%s.gltf" % name,
              gltf({"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3"}))
    chain = [{"children": [i + 1]} for i in range(99999)] + [{"mesh": 0}]
    write("gltf", "node_chain_100k.gltf", gltf(nodes=chain))
    write("gltf", "extras_nested_100k.gltf", gltf(extra={"extras": "@"}).replace('"@"', "[" * 100000 + "]" * 100000))
    write("gltf", "nodes_shared_2_40.gltf", gltf(nodes=shared_levels(40, False)))
    write("gltf", "nodes_shared_2_64.gltf", gltf(nodes=shared_levels(64, False)))
    write("gltf", "nodes_shared_2_24_mesh.gltf", gltf(nodes=shared_levels(24, True)))
    write("gltf", "node_cycle.gltf", gltf(nodes=[{"children": [1]}, {"children": [0], "mesh": 0}]))
    for name, uri in (("dotdot", "../outside.bin"), ("absolute", "/etc/passwd"), ("dot", "."),
                      ("slash", "/"), ("percent_dotdot", "%2e%2e/outside.bin"),
                      ("file_scheme", "file:///etc/passwd"), ("backslash", "..\\outside.bin"),
                      ("inner_dotdot", "sub/../../outside.bin"), ("fifo", "fifo.bin")):
        write("gltf", "buffer_uri_%s.gltf" % name, gltf(buffer={"byteLength": 36, "uri": uri}))
    write("gltf", "image_uri_dotdot.gltf", gltf(extra={"images": [{"uri": "../texture.png"}]}))
    write("gltf", "buffer_byte_length_0.gltf", gltf(buffer={"byteLength": 0, "uri": "data:application/octet-stream;base64,"}))
    write("gltf", "buffer_view_index_wraps.gltf",
          gltf({"bufferView": 4294967296, "componentType": 5126, "count": 3, "type": "VEC3"}))
    write("gltf", "stride_too_large.gltf", gltf(extra={"bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 36, "byteStride": 4096}]}))


def glb(json_text, bin_bytes=None, bin_length=None, total=None, json_length=None):
    body = json_text.encode()
    body += b" " * (-len(body) % 4)
    out = struct.pack("<II", json_length if json_length is not None else len(body), 0x4E4F534A) + body
    if bin_bytes is not None:
        out += struct.pack("<II", bin_length if bin_length is not None else len(bin_bytes), 0x004E4942) + bin_bytes
    return struct.pack("<4sII", b"glTF", 2, total if total is not None else 12 + len(out)) + out


def glb_files():
    doc = json.loads(gltf())
    doc["buffers"] = [{"byteLength": 36}]
    text = json.dumps(doc, separators=(",", ":"))
    write("glb", "bin_chunk_runs_8_past.glb", glb(text, TRIANGLE, bin_length=len(TRIANGLE) + 8))
    write("glb", "json_chunk_runs_past.glb", glb(text, TRIANGLE, json_length=4096))
    write("glb", "header_length_lies.glb", glb(text, TRIANGLE, total=1 << 20))
    write("glb", "bin_chunk_unaligned.glb", glb(text, TRIANGLE + b"\0", bin_length=37))
    short_header = glb(text) + b"\0\0\0\0"
    write("glb", "truncated_chunk_header.glb", short_header[:8] + struct.pack("<I", len(short_header)) + short_header[12:])
    write("glb", "version_1.glb", b"glTF" + struct.pack("<I", 1) + glb(text, TRIANGLE)[8:])
    doc["extras"] = "@"
    deep = json.dumps(doc, separators=(",", ":")).replace('"@"', "[" * 100000 + "]" * 100000)
    write("glb", "extras_nested_100k.glb", glb(deep, TRIANGLE))


if __name__ == "__main__":
    obj_files()
    ply_files()
    off_files()
    stl_files()
    gltf_files()
    glb_files()
