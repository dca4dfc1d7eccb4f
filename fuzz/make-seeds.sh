#!/usr/bin/env bash
# Writes the seed corpora of fuzz/corpus/ from real, small files: volumes made by Volt and by
# OpenVDB's vdb_tool, the sample models, and meshes, scans, images and scenes written here in
# each format's own layout. Run once when a target is added; the corpora are committed.
# Usage: fuzz/make-seeds.sh BUILD_DIR (a build with bin/volt)
set -euo pipefail
volt=$(cd "$1" && pwd)/bin/volt
mkdir -p "$(dirname "$0")/corpus"
cd "$(dirname "$0")/corpus"
mkdir -p vdb csg texture scene obj ply stl off gltf nifti inr slc tiff raw transfer image dicom

# Volumes: sampled (with and without color), a level set and a fog volume from vdb_tool.
"$volt" csg 'sphere(2)' -o vdb/sphere.vdb
"$volt" csg 'color([1, 0.5, 0], box([3, 3, 3]))' -o vdb/colored-box.vdb
vdb_tool -sphere r=3 dim=8 -o vdb/levelset.vdb > /dev/null
vdb_tool -sphere r=3 dim=8 -ls2fog -o vdb/fog.vdb > /dev/null

# Models and textures: the samples, and one expression of each kind.
cp ../../samples/nut.csg ../../samples/bolt.csg ../../samples/polygon.csg csg/
printf 'voxel_size = 0.5\nunion(sphere(3), translate([2, 0, 0], box([2, 2, 2])))\n' > csg/union.csg
printf 'difference(mesh("cube.obj"), volume("sphere.vdb"))\n' > csg/files.csg
printf 'a = 2 * (3 + 4) - 1\nscale([1, 2, 1], rotate([0, 45, 0], cylinder(radius = a / 4, height = 5)))\n' > csg/arith.csg
printf 'thread(5, 2, 10, depth = 1)\n' > csg/thread.csg
cp ../../samples/figure2-textured/bolt.texture texture/
printf 'marble(scale = 4, colors = [[0.9, 0.9, 0.85], [0.3, 0.3, 0.35]])\n' > texture/marble.texture
printf 'image("checker.png", projection = "cylindrical")\n' > texture/image.texture
printf 'checker(size = 2)\n' > texture/checker.texture

# Scenes naming the fixtures of fuzz/Fixtures.h.
cat > scene/iso.toml <<'S'
[image]
width = 16
height = 16
samples = 4
[camera]
eye = [0, 0, -20]
look_at = [0, 0, 0]
[[light]]
position = [10, 10, -10]
[[object]]
volume = "sphere.vdb"
method = "analytic"
material = { color = [1, 0.5, 0.5], reflection = 0.2 }
[[object]]
shape = "plane"
point = [0, -4, 0]
S
cat > scene/mip.toml <<'S'
[image]
width = 16
height = 16
adaptive = 0.1
[camera]
type = "orthographic"
eye = [0, 20, 0]
look_at = [0, 0, 0]
up = [0, 0, 1]
height = 12
[render]
background = [0.1, 0.1, 0.2]
[[object]]
volume = "sphere.vdb"
mode = "mip"
transfer = "ramp.tf"
clip = [{ point = [0, 0, 0], normal = [1, 0, 0] }]
S
cat > scene/composite.toml <<'S'
[camera]
eye = [5, 5, -20]
look_at = [0, 0, 0]
fov = 30
[[light]]
type = "directional"
direction = [0, -1, 1]
intensity = 0.8
[[object]]
volume = "sphere.vdb"
mode = "composite"
shading = "gradient"
step = 0.5
transfer = [[0, 0, 0, 0, 0], [1, 1, 1, 1, 0.5]]
transform = { translate = [1, 0, 0], rotate = [0, 30, 0], scale = 2 }
[[object]]
shape = "mesh"
mesh = "cube.obj"
material = { transmission = 0.5, ior = 1.3 }
[[object]]
shape = "polygon"
vertices = [[-5, -5, 5], [5, -5, 5], [0, 5, 5]]
S

# Meshes.
cat > obj/cube.obj <<'S'
mtllib in.mtl
v -1 -1 -1 1 0 0
v 1 -1 -1 0 1 0
v 1 1 -1 0 0 1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
vt 0 0
vt 1 0
vt 1 1
usemtl red
f 1/1 4/2 3/3 2/1
f 5 6 7 8
f -8 -7 -3 -4
f 3 4 8 7
f 2 3 7 6
f 1 5 8 4
#MTL
newmtl red
Kd 0.8 0.1 0.1
map_Kd checker.png
S
cat > ply/ascii.ply <<'S'
ply
format ascii 1.0
comment a tetrahedron with colors
element vertex 4
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
element face 4
property list uchar int vertex_indices
end_header
0 0 0 255 0 0
1 0 0 0 255 0
0 1 0 0 0 255
0 0 1 255 255 255
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
S
/usr/bin/python3 - <<'P'
import struct
verts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
faces = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
for name, fmt, endian in (("little.ply", "binary_little_endian", "<"), ("big.ply", "binary_big_endian", ">")):
    head = ("ply\nformat %s 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
            "element face 4\nproperty list uchar uint vertex_indices\nelement extra 1\nproperty short s\nend_header\n") % fmt
    body = b"".join(struct.pack(endian + "3d", *v) for v in verts)
    body += b"".join(struct.pack(endian + "B3I", 3, *f) for f in faces) + struct.pack(endian + "h", 7)
    open("ply/" + name, "wb").write(head.encode() + body)
tris = [[verts[i] for i in f] for f in faces]
open("stl/binary.stl", "wb").write(b"binary tetrahedron".ljust(80, b" ") + struct.pack("<I", 4) +
    b"".join(struct.pack("<12fH", 0, 0, 0, *[c for p in t for c in p], 0) for t in tris))
with open("stl/ascii.stl", "w") as f:
    f.write("solid tetra\n")
    for t in tris:
        f.write(" facet normal 0 0 0\n  outer loop\n" + "".join("   vertex %g %g %g\n" % p for p in t) + "  endloop\n endfacet\n")
    f.write("endsolid tetra\n")
with open("off/tetra.off", "w") as f:
    f.write("OFF\n# a tetrahedron\n4 4 6\n" + "".join("%g %g %g\n" % v for v in verts) + "".join("3 %d %d %d\n" % t for t in faces))
with open("off/colored.off", "w") as f:
    f.write("COFF 4 4 0\n" + "".join("%g %g %g 255 128 0 255\n" % v for v in verts) + "".join("3 %d %d %d 1 0 0\n" % t for t in faces))

# glTF: a tetrahedron with an index buffer, as .gltf (buffer as a data URI) and .glb.
import base64, json
pos = b"".join(struct.pack("<3f", *v) for v in verts)
idx = b"".join(struct.pack("<3H", *t) for t in faces)
buf = pos + idx
def doc(uri):
    d = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
         "nodes": [{"mesh": 0, "translation": [1, 0, 0], "children": [1]}, {"mesh": 0, "scale": [2, 2, 2]}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
         "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1]}}],
         "buffers": [{"byteLength": len(buf)}],
         "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                         {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 1]},
                       {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]}
    if uri: d["buffers"][0]["uri"] = uri
    return json.dumps(d).encode()
open("gltf/tetra.gltf", "wb").write(doc("data:application/octet-stream;base64," + base64.b64encode(buf).decode()))
j = doc(None); j += b" " * (-len(j) % 4); b = buf + b"\0" * (-len(buf) % 4)
open("gltf/tetra.glb", "wb").write(b"glTF" + struct.pack("<II", 2, 12 + 8 + len(j) + 8 + len(b)) +
    struct.pack("<I", len(j)) + b"JSON" + j + struct.pack("<I", len(b)) + b"BIN\0" + b)

# Draco: the tetrahedron compressed by draco_encoder (Debian's draco), as KHR_draco_mesh_compression.
import subprocess, tempfile
with tempfile.TemporaryDirectory() as t:
    open(t + "/t.obj", "w").write("".join("v %g %g %g\n" % v for v in verts) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces))
    subprocess.run(["draco_encoder", "-i", t + "/t.obj", "-o", t + "/t.drc"], check=True, capture_output=True)
    drc = open(t + "/t.drc", "rb").read()
draco = {"KHR_draco_mesh_compression": {"bufferView": 0, "attributes": {"POSITION": 0}}}
open("gltf/draco.gltf", "w").write(json.dumps({
    "asset": {"version": "2.0"}, "extensionsUsed": list(draco), "extensionsRequired": list(draco),
    "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "extensions": draco}]}],
    "buffers": [{"byteLength": len(drc), "uri": "data:application/octet-stream;base64," + base64.b64encode(drc).decode()}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(drc)}],
    "accessors": [{"componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                  {"componentType": 5123, "count": 12, "type": "SCALAR"}]}))

# meshopt: the tetrahedron through gltfpack (Debian's gltfpack): EXT_meshopt_compression views
# of KHR_mesh_quantization positions, in one .glb.
with tempfile.TemporaryDirectory() as t:
    open(t + "/t.gltf", "wb").write(doc("data:application/octet-stream;base64," + base64.b64encode(buf).decode()))
    subprocess.run(["gltfpack", "-i", t + "/t.gltf", "-o", "gltf/meshopt.glb", "-c"], check=True, capture_output=True)

# Scans: 4x3x2 volumes in each format.
vals = bytes(range(24))
def nifti(dtype, bitpix, data, sform, magic=b"n+1"):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, 4, 3, 2, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, dtype, bitpix)
    struct.pack_into("<8f", h, 76, 1, 0.5, 0.5, 2, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352)
    struct.pack_into("<ff", h, 112, 2, 1)
    if sform:
        struct.pack_into("<hh", h, 252, 0, 1)
        struct.pack_into("<12f", h, 280, 0.5, 0, 0, 10, 0, 0.5, 0, 20, 0, 0, 2, 30)
    else:
        struct.pack_into("<hh", h, 252, 1, 0)
        struct.pack_into("<6f", h, 256, 0, 0, 0.7071, 1, 2, 3)
    h[344:348] = magic + b"\0"
    return bytes(h) + b"\0" * 4 + data
open("nifti/uint8-sform.nii", "wb").write(nifti(2, 8, vals, True))
open("nifti/float-qform.nii", "wb").write(nifti(16, 32, struct.pack("<24f", *[i * 0.5 - 3 for i in range(24)]), False))
import gzip
open("nifti/int16.nii.gz", "wb").write(gzip.compress(nifti(4, 16, struct.pack("<24h", *range(-12, 12)), True)))
def inr(keys):
    head = "#INRIMAGE-4#{\nXDIM=4\nYDIM=3\nZDIM=2\nVDIM=1\n" + keys + "VX=0.5\nVY=0.5\nVZ=2\n"
    return (head + "\n" * (256 - len(head) - 4) + "##}\n").encode()
open("inr/uint8.inr", "wb").write(inr("TYPE=unsigned fixed\nPIXSIZE=8 bits\nCPU=decm\n") + vals)
open("inr/float-big.inr", "wb").write(inr("TYPE=float\nPIXSIZE=32 bits\nCPU=sun\n") + struct.pack(">24f", *range(24)))
icon = b"2 2 X\n" + bytes(12)
open("slc/raw.slc", "wb").write(b"11111\n4 3 2 8\n0.5 0.5 2.0\n0 0 0 0\n" + icon + vals)
rle = b"".join(b"%d X\n" % len(s) + s for s in (bytes([0x80 | 12]) + vals[:12] + b"\0", bytes([12, 7, 0])))
open("slc/rle.slc", "wb").write(b"11111\n4 3 2 8\n1 1 1\n0 0 0 1\n" + icon + rle)
for name, layout, data in (("u8.raw", bytes([4, 3, 2, 0, 0, 0, 0, 0]), vals),
                           ("f32-big-header.raw", bytes([2, 2, 2, 8, 1, 4, 1, 0]), b"HEAD" + struct.pack(">8f", *range(8))),
                           ("i16.raw", bytes([3, 2, 1, 3, 0, 0, 0, 0]), struct.pack("<6h", -3, -2, -1, 0, 1, 2))):
    open("raw/" + name, "wb").write(layout + data)

# TIFF: two 4x3 pages of 8-bit samples, then one of 16-bit, each an uncompressed baseline TIFF.
def tiff(pages, bits):
    out = bytearray(b"II*\0\0\0\0\0")
    prev = 4
    for page in pages:
        data_at = len(out); out += page
        if len(out) % 2: out += b"\0"
        ifd_at = len(out)
        struct.pack_into("<I", out, prev, ifd_at)
        tags = [(256, 3, 1, 4), (257, 3, 1, 3), (258, 3, 1, bits), (259, 3, 1, 1), (262, 3, 1, 1),
                (273, 4, 1, data_at), (277, 3, 1, 1), (278, 3, 1, 3), (279, 4, 1, len(page))]
        out += struct.pack("<H", len(tags)) + b"".join(struct.pack("<HHII", *t) for t in tags)
        prev = len(out); out += b"\0\0\0\0"
    return bytes(out)
open("tiff/stack8.tif", "wb").write(tiff([vals[:12], vals[12:]], 8))
open("tiff/page16.tif", "wb").write(tiff([struct.pack("<12H", *range(0, 1200, 100))], 16))
open("image/gray.tif", "wb").write(tiff([vals[:12]], 8))
P
printf '# value r g b alpha\n0 0 0 0 0\n0.5 1 0.5 0 0.25 # mid\n1 1 1 1 1\n' > transfer/ramp.tf
printf '10 1 0 0 0.5\n' > transfer/single.tf
# Images: an 8x8 render of the first scene, as PNG and JPEG.
(cd scene && for ext in png jpg; do
  sed 's/width = 16/width = 8/; s/height = 16/height = 8/; s/"sphere.vdb"/"..\/vdb\/sphere.vdb"/' iso.toml > /tmp/volt-seed.toml
  cp /tmp/volt-seed.toml ./.seed.toml && "$volt" render ./.seed.toml -o ../image/render.$ext; rm -f ./.seed.toml
done)

# DICOM: pydicom's small test files (python3-pydicom), one of each transfer syntax and an RT dose.
pydicom=/usr/lib/python3/dist-packages/pydicom/data/test_files
for f in MR_small MR_small_RLE MR_small_jpeg_ls_lossless MR_small_jp2klossless MR_small_bigendian MR_small_implicit \
         rtdose rtdose_rle; do
  cp "$pydicom/$f.dcm" dicom/
done
