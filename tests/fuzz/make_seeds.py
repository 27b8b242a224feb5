#!/usr/bin/env python3
"""Writes the fuzz targets' seed inputs into tests/fuzz/seeds/<target>/ (committed; rerun after
changing a format). Seeds are small valid inputs of each format, so that libFuzzer starts from
inputs that get past the first checks. Targets whose first byte picks a format get it prepended
(see each fuzz_*.cpp). Crash reproducers found by scripts/fuzz.sh go into the same folders, named
crash-*, and stay there as regression inputs. Plain Python: no packages needed."""
import pathlib
import io
import json
import shutil
import struct
import zipfile

root = pathlib.Path(__file__).resolve().parent
repo = root.parent.parent
seeds = root / "seeds"


def put(target, name, data):
    d = seeds / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def copy(target, files):
    for f in files:
        put(target, f.name, f.read_bytes())


# Scenes and transfer functions: the repository's own, small ones.
copy("scene", [repo / "scenes" / n for n in
               ["phantom-torso.json", "air-pockets.json", "dect-phantom-2d.json",
                "stroke-t2-flair.json", "phantom-vessels-shifted.json", "fused-phantoms.json"]])
copy("transfer_function", sorted((repo / "scenes" / "tf").glob("*.json"))[:8] +
     sorted((repo / "tf" / "presets").glob("*.json"))[:4])

# Imported formats: the first byte's low bit picks Slicer (1) or ParaView (0).
put("tf_import", "paraview.json", b"\0" + b'[{"Name": "m", "ColorSpace": "RGB", '
    b'"RGBPoints": [-1000, 0, 0, 0, 0, 1, 0.5, 0.2, 1000, 1, 1, 1], '
    b'"Points": [-1000, 0, 0.5, 0, 1000, 1, 0.5, 0]}]')
put("tf_import", "slicer.vp", b"\1" + b"1\n1\n0.9\n0.1\n0.2\n10\n"
    b"4 -1000 0 1000 0.8\n4 0 1 255 1\n8 -1000 0 0 0 1000 1 1 1\n")

# Rule expressions.
for i, rule in enumerate(["air near blood", "bone inside soft-tissue",
                          "contrast near bone > 0.2 and not near air",
                          "lung near (blood or contrast) < 0.5", "'My Label' near air"]):
    put("spatial_rule", f"rule{i}.txt", rule)

# Headers: the first byte's low bit picks MetaImage (1) or NRRD (0).
nrrd = ("NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\nspace: left-posterior-superior\n"
        "space directions: (1,0,0) (0,1,0) (0,0,2)\nspace origin: (0,0,0)\nendian: little\n"
        "encoding: raw\ndata file: x.raw\n")
mha = ("ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
       "ElementSpacing = 1 1 2\nOffset = 0 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\n"
       "ElementDataFile = x.raw\n")
put("volume_headers", "header.nhdr", b"\0" + nrrd.encode())
put("volume_headers", "header.mhd", b"\1" + mha.encode())

# Whole volume files: the first byte picks .nii .nrrd .mha .vtk .vti .dcm (0..5).
voxels = struct.pack("<24h", *range(24))
nifti = bytearray(352)
struct.pack_into("<i", nifti, 0, 348)
struct.pack_into("<8h", nifti, 40, 3, 4, 3, 2, 1, 1, 1, 1)  # dim
struct.pack_into("<hh", nifti, 70, 4, 16)                   # datatype int16, bitpix
struct.pack_into("<8f", nifti, 76, 1, 1, 1, 2, 0, 0, 0, 0)  # pixdim
struct.pack_into("<f", nifti, 108, 352.0)                   # vox_offset
struct.pack_into("<ff", nifti, 112, 1.0, 0.0)               # scl_slope, scl_inter
struct.pack_into("<hh", nifti, 252, 0, 1)                   # qform_code 0, sform_code 1
struct.pack_into("<12f", nifti, 280, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, 0)  # srow_x/y/z
nifti[344:348] = b"n+1\0"
put("volume_file", "tiny.nii", b"\0" + bytes(nifti) + voxels)
put("volume_file", "tiny.nrrd", b"\1" + nrrd.replace("data file: x.raw\n", "").encode()
    + b"\n" + voxels)
put("volume_file", "tiny.mha", b"\2" + mha.replace("x.raw", "LOCAL").encode() + voxels)
vtk_legacy = ("# vtk DataFile Version 3.0\ntiny\nBINARY\nDATASET STRUCTURED_POINTS\n"
              "DIMENSIONS 4 3 2\nSPACING 1 1 2\nORIGIN 0 0 0\nPOINT_DATA 24\n"
              "SCALARS v short 1\nLOOKUP_TABLE default\n")
put("volume_file", "tiny.vtk", b"\3" + vtk_legacy.encode() + struct.pack(">24h", *range(24)))
vti = ('<?xml version="1.0"?>\n<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">'
       '<ImageData WholeExtent="0 3 0 2 0 1" Origin="0 0 0" Spacing="1 1 2">'
       '<Piece Extent="0 3 0 2 0 1"><PointData Scalars="v">'
       '<DataArray type="Int16" Name="v" format="ascii">'
       + " ".join(str(i) for i in range(24)) + "</DataArray></PointData></Piece></ImageData>"
       "</VTKFile>\n")
put("volume_file", "tiny.vti", b"\4" + vti.encode())

# Meshes: the first byte picks .stl .ply .obj .vtk .vtp (0..4).
put("mesh_file", "tri.stl", b"\0" + b"solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
    b"vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n")
put("mesh_file", "tri.ply", b"\1" + b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
    b"property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
    b"end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
put("mesh_file", "tri.obj", b"\2" + b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3\n")
put("mesh_file", "tri.vtk", b"\3" + b"# vtk DataFile Version 3.0\ntri\nASCII\nDATASET POLYDATA\n"
    b"POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\nLINES 1 3\n2 0 2\n")
put("mesh_file", "tri.vtp", b"\4" + b'<?xml version="1.0"?>\n<VTKFile type="PolyData" '
    b'version="0.1" byte_order="LittleEndian"><PolyData><Piece NumberOfPoints="3" '
    b'NumberOfPolys="1"><Points><DataArray type="Float32" NumberOfComponents="3" '
    b'format="ascii">0 0 0 1 0 0 0 1 0</DataArray></Points><Polys><DataArray type="Int32" '
    b'Name="connectivity" format="ascii">0 1 2</DataArray><DataArray type="Int32" '
    b'Name="offsets" format="ascii">3</DataArray></Polys></Piece></PolyData></VTKFile>\n')
# TRX streamlines: the first byte's low bit picks a .trx zip archive (0) or a directory (1) whose
# files the rest holds, split at each "EASELENTRY", each "<name>\n<bytes>".
def trx_entries(position_type, offset_type, sentinel):
    lines = [[(1, 2, 3), (1.5, 2, 3), (2, 2.5, 3), (2, 3, 3.5)], [(-4, 0, 8), (-4, 1, 8)],
             [(10, -10, 0.25), (10, -9, 0), (11, -9, -0.5)]]
    points = [c for line in lines for p in line for c in p]
    starts = [0]
    for line in lines:
        starts.append(starts[-1] + len(line))
    if not sentinel:
        starts.pop()
    header = {"DIMENSIONS": [20, 30, 40],
              "VOXEL_TO_RASMM": [[2, 0, 0, -20], [0, 2, 0, -30], [0, 0, 2, -40], [0, 0, 0, 1]],
              "NB_VERTICES": len(points) // 3, "NB_STREAMLINES": len(lines)}
    codes = {"float16": "e", "float32": "f", "float64": "d", "uint32": "I", "uint64": "Q"}
    return [("header.json", json.dumps(header).encode()),
            ("positions.3." + position_type,
             struct.pack("<%d%s" % (len(points), codes[position_type]), *points)),
            ("offsets." + offset_type,
             struct.pack("<%d%s" % (len(starts), codes[offset_type]), *starts)),
            ("dps/", b""), ("dps/weight.float32", struct.pack("<3f", 0.5, 1, 2)),
            ("groups/", b""), ("groups/AF_L.uint32", struct.pack("<2I", 0, 2))]


def trx_zip(entries, method):
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for name, data in entries:
            info = zipfile.ZipInfo(name, date_time=(2024, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_STORED if name.endswith("/") else method
            z.writestr(info, data)
    return out.getvalue()


put("trx_file", "stored.trx", b"\0" + trx_zip(trx_entries("float32", "uint32", True),
                                               zipfile.ZIP_STORED))
put("trx_file", "deflated.trx", b"\2" + trx_zip(trx_entries("float16", "uint64", False),
                                                 zipfile.ZIP_DEFLATED))
put("trx_file", "directory", b"\1" + b"EASELENTRY".join(
    name.encode() + b"\n" + data for name, data in trx_entries("float64", "uint32", False)
    if "/" not in name))
# DICOM directories: the input is split at each "EASELSLICE" into the files of one folder.
# A 3-slice 8x6 CT series in explicit VR little endian, written by hand (no packages here).
def dicom_element(group, element, vr, value):
    if isinstance(value, str):
        value = value.encode()
        if len(value) % 2:
            value += b"\0" if vr == "UI" else b" "
    head = struct.pack("<HH", group, element) + vr.encode()
    if vr in ("OB", "OW", "SQ", "UN", "UT"):
        return head + b"\0\0" + struct.pack("<I", len(value)) + value
    return head + struct.pack("<H", len(value)) + value


def dicom_slice(k):
    sop = f"1.2.826.0.1.3680043.2.1125.9.{k + 1}"
    meta = (dicom_element(0x0002, 0x0001, "OB", b"\0\1")
            + dicom_element(0x0002, 0x0002, "UI", "1.2.840.10008.5.1.4.1.1.2")
            + dicom_element(0x0002, 0x0003, "UI", sop)
            + dicom_element(0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1"))
    meta = dicom_element(0x0002, 0x0000, "UL", struct.pack("<I", len(meta))) + meta
    us = lambda v: struct.pack("<H", v)
    body = b"".join([
        dicom_element(0x0008, 0x0016, "UI", "1.2.840.10008.5.1.4.1.1.2"),
        dicom_element(0x0008, 0x0018, "UI", sop),
        dicom_element(0x0008, 0x0060, "CS", "CT"),
        dicom_element(0x0010, 0x0010, "PN", "Fuzz^Seed"),
        dicom_element(0x0018, 0x0050, "DS", "2"),
        dicom_element(0x0018, 0x0060, "DS", "120"),
        dicom_element(0x0020, 0x000D, "UI", "1.2.826.0.1.3680043.2.1125.9"),
        dicom_element(0x0020, 0x000E, "UI", "1.2.826.0.1.3680043.2.1125.9.100"),
        dicom_element(0x0020, 0x0013, "IS", str(k + 1)),
        dicom_element(0x0020, 0x0032, "DS", f"0\\0\\{2 * k}"),
        dicom_element(0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0"),
        dicom_element(0x0020, 0x0052, "UI", "1.2.826.0.1.3680043.2.1125.9.200"),
        dicom_element(0x0028, 0x0002, "US", us(1)),
        dicom_element(0x0028, 0x0004, "CS", "MONOCHROME2"),
        dicom_element(0x0028, 0x0010, "US", us(6)),
        dicom_element(0x0028, 0x0011, "US", us(8)),
        dicom_element(0x0028, 0x0030, "DS", "0.5\\0.5"),
        dicom_element(0x0028, 0x0100, "US", us(16)),
        dicom_element(0x0028, 0x0101, "US", us(12)),
        dicom_element(0x0028, 0x0102, "US", us(11)),
        dicom_element(0x0028, 0x0103, "US", us(1)),
        dicom_element(0x0028, 0x1052, "DS", "-1024"),
        dicom_element(0x0028, 0x1053, "DS", "1"),
        dicom_element(0x7FE0, 0x0010, "OW", struct.pack("<48h", *range(48 * k, 48 * k + 48))),
    ])
    return b"\0" * 128 + b"DICM" + meta + body


put("dicom_directory", "three-slices", b"EASELSLICE".join(dicom_slice(k) for k in range(3)))
put("dicom_directory", "one-slice", dicom_slice(0))
put("dicom_directory", "slice-and-text",
    dicom_slice(1) + b"EASELSLICE" + b"not a DICOM file\n")
print("seeds written to", seeds)
