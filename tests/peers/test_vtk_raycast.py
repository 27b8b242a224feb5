#!/usr/bin/python3
"""Checks of the VTK peer (vtk_raycast.py): bad input, and the image model it relies on.

    LP_NUM_THREADS=2 xvfb-run -a /usr/bin/python3 tests/peers/test_vtk_raycast.py [-v]

The image-model tests measure VTK 9.1 itself (first sample position, step units, uint8 lookup
scale, PNG orientation) with tiny synthetic volumes whose pixels have a closed-form value, so a
VTK upgrade that changes any of these fails here instead of silently shifting the benchmark's
error numbers. The MultiVolume* tests do the same for "volumes" specs rendered through
vtkMultiVolume (per-volume TF and unit distance, the per-step compositing order where volumes
overlap, the shared sample lattice, sampling out to the voxel faces, the bounds workaround).
About 6-10 s on llvmpipe.
"""

import contextlib
import io
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_raycast  # noqa: E402


def read_png_rgb(path):
    """Minimal decoder for the PNGs vtkPNGWriter writes (8-bit RGB, not interlaced).

    Independent of VTK on purpose: vtkPNGReader would undo vtkPNGWriter's row order.
    """
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert (depth, ctype, interlace) == (8, 2, 0), "expected 8-bit RGB, no interlace"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 3
    out = np.zeros((height, stride), np.int32)
    prev = np.zeros(stride, np.int32)
    for y in range(height):
        ftype = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, np.int32)
        for x in range(stride):
            a = cur[x - 3] if x >= 3 else 0
            b = prev[x]
            c = prev[x - 3] if x >= 3 else 0
            if ftype == 0:
                pred = 0
            elif ftype == 1:
                pred = a
            elif ftype == 2:
                pred = b
            elif ftype == 3:
                pred = (a + b) // 2
            else:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + pred) & 0xFF
        out[y] = cur
        prev = cur
    return out.reshape(height, width, 3).astype(np.uint8)


class PeerCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write_volume(self, voxels_zyx, vtype, name="vol.raw"):
        path = os.path.join(self.dir, name)
        np.ascontiguousarray(voxels_zyx).astype(vtk_raycast.VOXEL_TYPES[vtype]).tofile(path)
        return path

    def spec(self, raw, dims, vtype, points, **over):
        spec = {
            "volume": {"raw": raw, "dims": list(dims), "type": vtype,
                       "voxel_to_world": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
                       "rescale": [1, 0]},
            "transfer_function": {"points": points, "opacity_unit_distance": 1.0},
            "camera": {"eye": [0, 0, -100], "target": [0, 0, 0], "up": [0, 1, 0],
                       "fov_y_degrees": 10},
            "size": [33, 33], "sample_distance_mm": 0.5, "shading": False,
            "background": [0, 0, 0], "interpolation": "linear",
        }
        for key, value in over.items():
            if key in spec["volume"]:
                spec["volume"][key] = value
            elif key in spec["camera"]:
                spec["camera"][key] = value
            elif key == "opacity_unit_distance":
                spec["transfer_function"][key] = value
            else:
                spec[key] = value
        return spec

    def write_spec(self, spec, name="spec.json"):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            if isinstance(spec, str):
                f.write(spec)
            else:
                json.dump(spec, f)
        return path

    def run_peer(self, spec_path, frames=1, warmup=1, raw_lookup=False):
        out_json = os.path.join(self.dir, "result.json")
        out_png = os.path.join(self.dir, "image.png")
        err = io.StringIO()
        argv = ["--spec", spec_path, "--out-json", out_json, "--out-png", out_png,
                "--frames", str(frames), "--warmup", str(warmup)]
        if raw_lookup:
            argv.append("--raw-lookup")
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            rc = vtk_raycast.main(argv)
        return rc, err.getvalue(), out_json, out_png

    def render(self, spec, **kw):
        rc, err, out_json, out_png = self.run_peer(self.write_spec(spec), **kw)
        self.assertEqual(rc, 0, err)
        with open(out_json) as f:
            result = json.load(f)
        return result, read_png_rgb(out_png)


class BadInput(PeerCase):
    def good_spec(self):
        raw = self.write_volume(np.zeros((4, 4, 4)), "uint8")
        return self.spec(raw, (4, 4, 4), "uint8", [[0, 1, 1, 1, 0.5]])

    def assert_fails(self, spec_path, *fragments):
        rc, err, _, _ = self.run_peer(spec_path)
        self.assertEqual(rc, 2, err)
        for fragment in fragments:
            self.assertIn(fragment, err)

    def test_missing_spec_file(self):
        path = os.path.join(self.dir, "nope.json")
        self.assert_fails(path, path, "no such file")

    def test_invalid_json(self):
        path = self.write_spec("{ not json")
        self.assert_fails(path, path, "not valid JSON")

    def test_missing_key(self):
        spec = self.good_spec()
        del spec["camera"]["fov_y_degrees"]
        path = self.write_spec(spec)
        self.assert_fails(path, path, "camera.fov_y_degrees")

    def test_bad_values(self):
        cases = [
            ("type", {"type": "int32"}, "volume.type"),
            ("dims", {"dims": [4, 4]}, "volume.dims"),
            ("slope", {"rescale": [0, 1]}, "slope"),
            ("step", {"sample_distance_mm": 0}, "sample_distance_mm"),
            ("up", {"up": [0, 0, 1]}, "camera.up"),
            ("fov", {"fov_y_degrees": 180}, "fov_y_degrees"),
            ("interp", {"interpolation": "cubic"}, "interpolation"),
            ("shading", {"shading": "yes"}, "shading"),
            ("unit", {"opacity_unit_distance": -1}, "opacity_unit_distance"),
        ]
        for name, over, fragment in cases:
            with self.subTest(name):
                spec = self.good_spec()
                spec.update({k: v for k, v in over.items() if k in spec})
                for k, v in over.items():
                    for part in ("volume", "camera", "transfer_function"):
                        if k in spec[part]:
                            spec[part][k] = v
                path = self.write_spec(spec)
                self.assert_fails(path, path, fragment)

    def test_tf_points(self):
        for name, points in [("empty", []), ("short", [[0, 1, 1, 1]]),
                             ("range", [[0, 1, 1, 2, 0]]),
                             ("order", [[10, 1, 1, 1, 0], [0, 1, 1, 1, 1]])]:
            with self.subTest(name):
                spec = self.good_spec()
                spec["transfer_function"]["points"] = points
                path = self.write_spec(spec)
                self.assert_fails(path, path, "transfer_function.points")

    def test_raw_missing(self):
        spec = self.good_spec()
        spec["volume"]["raw"] = os.path.join(self.dir, "absent.raw")
        self.assert_fails(self.write_spec(spec), "absent.raw", "no such file")

    def test_raw_wrong_size(self):
        spec = self.good_spec()
        spec["volume"]["dims"] = [4, 4, 5]
        self.assert_fails(self.write_spec(spec), spec["volume"]["raw"], "64 bytes", "need 80")

    def test_shear_refused(self):
        spec = self.good_spec()
        spec["volume"]["voxel_to_world"] = [1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
        path = self.write_spec(spec)
        self.assert_fails(path, path, "shear")

    def test_bad_frames_argument(self):
        with contextlib.redirect_stderr(io.StringIO()), self.assertRaises(SystemExit) as cm:
            vtk_raycast.main(["--spec", "s.json", "--out-json", "r.json", "--out-png", "i.png",
                              "--frames", "0"])
        self.assertEqual(cm.exception.code, 2)


# A ray through the centre pixel of an odd-sized image runs exactly along the view axis.
AXIS = {"eye": [3.5, 3.5, -100.0], "target": [3.5, 3.5, 31.0], "up": [0, 1, 0], "size": [33, 33]}


def centre(img):
    h, w, _ = img.shape
    return img[h // 2, w // 2].astype(float)


class ImageModel(PeerCase):
    def test_first_sample_is_one_step_past_the_voxel_centre_face(self):
        # v = k along z, float32 (no integer normalisation); opaque everywhere; red = v on
        # [0, 1]. The ray enters the box of voxel centres at z = 0, so the first sample's
        # value is its distance past the entry: 0 if sampled at the entry, 0.3 one step in.
        nz = 32
        vox = np.broadcast_to(np.arange(nz, dtype=np.float32)[:, None, None], (nz, 8, 8))
        raw = self.write_volume(vox, "float32")
        points = [[0, 0, 0, 0, 1], [1, 1, 0, 0, 1], [31, 1, 0, 0, 1]]
        spec = self.spec(raw, (8, 8, nz), "float32", points, sample_distance_mm=0.3, **AXIS)
        _, img = self.render(spec)
        self.assertAlmostEqual(centre(img)[0], 255 * 0.3, delta=3)

    def slab_alpha(self, voxel_to_world, dims, step, a=0.05):
        vox = np.full(dims[::-1], 7, np.uint8)
        raw = self.write_volume(vox, "uint8")
        spec = self.spec(raw, dims, "uint8", [[0, 1, 1, 1, a]], voxel_to_world=voxel_to_world,
                         sample_distance_mm=step, **AXIS)
        _, img = self.render(spec)
        return centre(img)[0] / 255.0

    def test_world_step_equals_sample_distance_with_anisotropic_spacing(self):
        # Uniform slab 62 mm deep (32 voxels of 2 mm) along the ray. Samples sit at k*0.7 mm
        # for k = 1..88, so alpha = 1 - (1 - a)^(88 * 0.7 / unit). Stepping in voxel units
        # instead would give 44 samples and alpha 0.79.
        step, a = 0.7, 0.05
        n = math.floor(62 / step)
        expected = 1 - (1 - a) ** (n * step)
        diag = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]
        self.assertAlmostEqual(self.slab_alpha(diag, (8, 8, 32), step, a), expected,
                               delta=2.5 / 255)
        # The same world box stored with permuted, reflected axes: i -> z (2 mm),
        # j -> -x, k -> y. The result must not change.
        permuted = [0, -1, 0, 7, 0, 0, 1, 0, 2, 0, 0, 0, 0, 0, 0, 1]
        self.assertAlmostEqual(self.slab_alpha(permuted, (32, 8, 8), step, a), expected,
                               delta=2.5 / 255)

    def red_at(self, vtype, lo, hi, v, half, raw_lookup):
        """Red of an opaque volume of stored value v (range [lo, hi]) under a TF whose red
        ramps 0 -> 1 over [v - half, v + half]."""
        vox = np.full((16, 8, 8), v, np.float64)
        vox[0, 0, 0], vox[15, 7, 7] = lo, hi  # sets VTK's table range, off the centre ray
        raw = self.write_volume(vox, vtype)
        points = [[lo, 0, 0, 0, 1], [v - half, 0, 0, 0, 1], [v + half, 1, 0, 0, 1],
                  [hi, 1, 0, 0, 1]]
        spec = self.spec(raw, (8, 8, 16), vtype, points, **AXIS)
        result, img = self.render(spec, raw_lookup=raw_lookup)
        self.assertEqual(result["mapping"]["lookup"]["table_widths"]["color"], 1024)
        return centre(img)[0]

    def test_lookup_tables_read_tf_at_the_stored_value(self):
        # VTK alone reads the colour table at x = lo + R*(u*N - 0.5)/(N - 1) with
        # u = (k*v - lo)/R, N = 1024; the peer's knot warp undoes both offsets.
        for vtype, lo, hi, v, half in [("uint8", 0, 255, 128, 2), ("int16", -1000, 1000, 900, 4),
                                       ("uint16", 0, 2000, 900, 4),
                                       ("float32", -1000, 1000, 900, 4)]:
            with self.subTest(vtype):
                k = vtk_raycast.NORMALISATION_SCALE[vtype]
                n, r = 1024, hi - lo
                x = lo + r * ((k * v - lo) / r * n - 0.5) / (n - 1)
                vtk_red = 255 * min(1.0, max(0.0, (x - (v - half)) / (2 * half)))
                self.assertAlmostEqual(self.red_at(vtype, lo, hi, v, half, True), vtk_red,
                                       delta=2.5)
                self.assertAlmostEqual(self.red_at(vtype, lo, hi, v, half, False), 127.5,
                                       delta=2.5)

    def test_step_in_the_tf_survives(self):
        # Two knots at one value make a step; VTK would keep only the second knot.
        vox = np.full((16, 8, 8), 128, np.uint8)
        vox[0, 0, 0], vox[15, 7, 7] = 0, 255
        raw = self.write_volume(vox, "uint8")
        for edge, expect_red in [(127, False), (129, True)]:
            with self.subTest(edge=edge):
                points = [[0, 1, 0, 0, 1], [edge, 1, 0, 0, 1], [edge, 0, 1, 0, 1],
                          [255, 0, 1, 0, 1]]
                spec = self.spec(raw, (8, 8, 16), "uint8", points, **AXIS)
                result, img = self.render(spec)
                self.assertEqual(result["vtk_warnings"], [])
                self.assertEqual(result["mapping"]["lookup"]["table_widths"]["color"], 16384)
                r, g, _ = centre(img)
                self.assertEqual((r > 250, g > 250), (expect_red, not expect_red), (r, g))

    def test_png_is_top_first_and_x_is_right(self):
        # Opaque only where x >= 4 and z >= 4; seen from -y with z up, +x is to the right.
        vox = np.zeros((8, 8, 8), np.uint8)
        vox[4:, :, 4:] = 255
        raw = self.write_volume(vox, "uint8")
        points = [[0, 1, 1, 1, 0], [100, 1, 1, 1, 0], [200, 1, 1, 1, 1]]
        spec = self.spec(raw, (8, 8, 8), "uint8", points, eye=[3.5, -60, 3.5],
                         target=[3.5, 3.5, 3.5], up=[0, 0, 1], fov_y_degrees=20,
                         size=[40, 32])
        result, img = self.render(spec)
        self.assertEqual(result["rows"], "top-first")
        self.assertEqual(img.shape, (32, 40, 3))
        h, w = img.shape[0] // 2, img.shape[1] // 2
        quads = {"top-left": img[:h, :w], "top-right": img[:h, w:],
                 "bottom-left": img[h:, :w], "bottom-right": img[h:, w:]}
        means = {k: float(q.mean()) for k, q in quads.items()}
        self.assertGreater(means["top-right"], 10, means)
        for k in ("top-left", "bottom-left", "bottom-right"):
            self.assertLess(means[k], 2, means)


class Result(PeerCase):
    def test_timings_and_fields(self):
        vox = np.random.default_rng(1).integers(0, 255, (16, 16, 16), dtype=np.uint8)
        raw = self.write_volume(vox, "uint8")
        spec = self.spec(raw, (16, 16, 16), "uint8", [[0, 0, 0, 0, 0], [255, 1, 0.5, 0.2, 0.5]],
                         eye=[7.5, 7.5, -60], target=[7.5, 7.5, 7.5])
        result, flat = self.render(spec, frames=3, warmup=1)
        self.assertEqual(result["frames"], 3)
        self.assertEqual(len(result["frame_ms"]), 3)
        self.assertLessEqual(result["min_ms"], result["median_ms"])
        self.assertLessEqual(result["median_ms"], max(result["frame_ms"]))
        self.assertTrue(result["renderer"] and result["renderer"] != "unknown")
        self.assertEqual(result["lp_num_threads"], os.environ.get("LP_NUM_THREADS"))
        self.assertEqual(result["size"], [33, 33])
        self.assertGreater(flat.max(), 0)

        spec["shading"] = True
        _, shaded = self.render(spec)
        self.assertGreater(np.abs(shaded.astype(int) - flat.astype(int)).max(), 10)


# ----------------------------------------------------------------------------------------------
# Multi-volume specs ("volumes": [...]) rendered through vtkMultiVolume


def translation(tx=0.0, ty=0.0, tz=0.0):
    return [1, 0, 0, tx, 0, 1, 0, ty, 0, 0, 1, tz, 0, 0, 0, 1]


class MultiCase(PeerCase):
    def entry(self, name, voxels_zyx, vtype, points, voxel_to_world=None, unit=1.0):
        nz, ny, nx = voxels_zyx.shape
        return {"raw": self.write_volume(voxels_zyx, vtype, name + ".raw"),
                "dims": [nx, ny, nz], "type": vtype,
                "voxel_to_world": voxel_to_world or translation(),
                "transfer_function": {"points": points, "opacity_unit_distance": unit}}

    def box(self, name, points, voxel_to_world=None, unit=1.0, shape=(8, 8, 8)):
        """A constant uint8 box (value 7): its colour and alpha are the TF's everywhere."""
        return self.entry(name, np.full(shape, 7, np.uint8), "uint8", points, voxel_to_world,
                          unit)

    def multi_spec(self, volumes, **over):
        spec = {"volumes": volumes,
                "camera": {"eye": [3.5, 3.5, -100], "target": [3.5, 3.5, 3.5], "up": [0, 1, 0],
                           "fov_y_degrees": 10},
                "size": [33, 33], "sample_distance_mm": 0.5, "shading": False,
                "background": [0, 0, 0], "interpolation": "linear"}
        for key, value in over.items():
            if key in spec["camera"]:
                spec["camera"][key] = value
            else:
                spec[key] = value
        return spec

    def single_spec(self, entry, **over):
        """The same volume as a one-volume spec, for comparison."""
        spec = self.multi_spec([], **over)
        del spec["volumes"]
        spec["volume"] = {k: v for k, v in entry.items() if k != "transfer_function"}
        spec["transfer_function"] = entry["transfer_function"]
        return spec


class MultiVolumeBadInput(MultiCase):
    def good(self):
        return self.multi_spec([self.box("a", [[0, 1, 0, 0, 1]]),
                                self.box("b", [[0, 0, 1, 0, 1]], translation(12))])

    def assert_fails(self, spec, *fragments):
        path = self.write_spec(spec)
        rc, err, _, _ = self.run_peer(path)
        self.assertEqual(rc, 2, err)
        for fragment in (path,) + fragments:
            self.assertIn(fragment, err)

    def test_volumes_must_be_a_list(self):
        spec = self.good()
        spec["volumes"] = spec["volumes"][0]
        self.assert_fails(spec, "'volumes' must be a list")

    def test_one_volume_is_refused(self):
        spec = self.good()
        spec["volumes"] = spec["volumes"][:1]
        self.assert_fails(spec, "'volumes'", "at least 2")

    def test_volume_and_volumes_together_are_refused(self):
        spec = self.good()
        spec["volume"] = {k: v for k, v in spec["volumes"][0].items()
                          if k != "transfer_function"}
        self.assert_fails(spec, "'volumes'", "'volume'", "not both")

    def test_bad_entry_names_its_index(self):
        def drop_tf(v):
            del v["transfer_function"]

        def set_key(key, value):
            return lambda v: v.__setitem__(key, value)

        def set_tf(key, value):
            return lambda v: v["transfer_function"].__setitem__(key, value)

        cases = [
            ("dims", set_key("dims", [8, 8]), "'volumes[1].dims'"),
            ("type", set_key("type", "int32"), "'volumes[1].type'"),
            ("no tf", drop_tf, "'volumes[1].transfer_function'"),
            ("points", set_tf("points", [[0, 1, 1, 2, 0]]),
             "'volumes[1].transfer_function.points[0]'"),
            ("unit", set_tf("opacity_unit_distance", 0),
             "'volumes[1].transfer_function.opacity_unit_distance'"),
            ("shear", set_key("voxel_to_world", [1, 0.3, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0,
                                                  0, 0, 0, 1]),
             "'volumes[1].voxel_to_world'"),
        ]
        for name, change, fragment in cases:
            with self.subTest(name):
                spec = self.good()
                change(spec["volumes"][1])
                self.assert_fails(spec, fragment)
        with self.subTest("not an object"):
            spec = self.good()
            spec["volumes"].append(7)
            self.assert_fails(spec, "'volumes[2]' must be a JSON object")
        with self.subTest("raw missing"):
            spec = self.good()
            spec["volumes"][1]["raw"] = os.path.join(self.dir, "absent.raw")
            rc, err, _, _ = self.run_peer(self.write_spec(spec))
            self.assertEqual(rc, 2, err)
            self.assertIn("absent.raw", err)
            self.assertIn("volumes[1].raw", err)

    def test_shading_is_refused(self):
        spec = self.good()
        spec["shading"] = True
        self.assert_fails(spec, "'shading'", "multi-volume")


def composite(steps, samples):
    """Front-to-back over operator applied to `samples` [(r, g, b, corrected a), ...] in order,
    at each of `steps` steps: what VTK's multi-volume loop does where the volumes overlap."""
    colour, alpha = np.zeros(3), 0.0
    for _ in range(steps):
        for *rgb, a in samples:
            colour += (1 - alpha) * a * np.array(rgb)
            alpha += (1 - alpha) * a
    return colour, alpha


# Two boxes side by side, seen from -z with y up: +x is to the LEFT of the image. Box a covers
# x 0..7 (centre 3.5), box b x 12..19 (centre 15.5); the eye looks at x = 9.5, the gap.
SIDE_BY_SIDE = {"eye": [9.5, 3.5, -100], "target": [9.5, 3.5, 3.5], "fov_y_degrees": 12,
                "size": [65, 33]}


def column_of(x_world, z_world=0.0):
    """Image column of world x on the plane z = z_world in the SIDE_BY_SIDE view."""
    half_width = (100 + z_world) * math.tan(math.radians(6)) * 65 / 33
    return round(32 - (x_world - 9.5) / half_width * 32.5)


class MultiVolumeModel(MultiCase):
    def test_disjoint_boxes_keep_their_own_colour_and_unit_distance(self):
        # Both boxes span z 0..7 with the bounding box, so each ray through them takes the
        # samples z = 0.6 k, k = 1..11, and alpha = 1 - (1 - a)^(11 * 0.6 / unit) with each
        # volume's own unit distance: 0.288 (red, unit 1) and 0.081 (green, unit 4).
        a, d, n = 0.05, 0.6, 11
        red = self.box("a", [[0, 1, 0, 0, a]], unit=1.0)
        green = self.box("b", [[0, 0, 1, 0, a]], translation(12), unit=4.0)
        result, img = self.render(self.multi_spec([red, green], sample_distance_mm=d,
                                                  **SIDE_BY_SIDE))
        self.assertEqual(result["volume_count"], 2)
        row = img[16].astype(float)
        at_red, at_green, gap = row[column_of(3.5)], row[column_of(15.5)], row[column_of(9.5)]
        self.assertAlmostEqual(at_red[0], 255 * (1 - (1 - a) ** (n * d / 1.0)), delta=2.5)
        self.assertAlmostEqual(at_green[1], 255 * (1 - (1 - a) ** (n * d / 4.0)), delta=2.5)
        self.assertEqual((at_red[1], at_red[2], at_green[0], at_green[2]), (0, 0, 0, 0))
        self.assertEqual(list(gap), [0, 0, 0])

    def test_overlap_composites_each_step_in_port_order(self):
        # Two coincident boxes, red a = 0.2 and green a = 0.1, unit 1, step 0.5: 14 steps, and
        # at each one volume 0's sample goes over volume 1's. Swapping the ports changes the
        # colour (not the alpha): (160, 70) against (152, 78).
        d, n = 0.5, 14
        red = (1, 0, 0, 1 - (1 - 0.2) ** d)
        green = (0, 1, 0, 1 - (1 - 0.1) ** d)
        for order in ("red first", "green first"):
            with self.subTest(order):
                boxes = [self.box("r", [[0, 1, 0, 0, 0.2]]), self.box("g", [[0, 0, 1, 0, 0.1]])]
                samples = [red, green]
                if order == "green first":
                    boxes.reverse()
                    samples.reverse()
                _, img = self.render(self.multi_spec(boxes, sample_distance_mm=d))
                colour, _ = composite(n, samples)
                got = centre(img)
                self.assertAlmostEqual(got[0], 255 * colour[0], delta=2.5, msg=order)
                self.assertAlmostEqual(got[1], 255 * colour[1], delta=2.5, msg=order)
        # Neither a sum of the two volumes nor each volume composited on its own.
        self.assertGreater(abs(composite(n, [red, green])[0][0]
                               - composite(n, [green, red])[0][0]) * 255, 6)

    def test_samples_lie_on_the_bounding_box_lattice(self):
        # v = z index, float32, opaque from v = 5 with red = v - 5: the first sample past
        # z = 5 sets the pixel. The bounding box starts at z = -4 (another volume), so the
        # samples are at -4 + 0.35 k and the first past 5 is 5.1 (red 25.5). From box a's own
        # entry it would be 5.25 (red 63.75), which is what a single-volume render shows.
        ramp = np.broadcast_to(np.arange(32, dtype=np.float32)[:, None, None], (32, 8, 8))
        points = [[0, 0, 0, 0, 0], [5, 0, 0, 0, 0], [5, 0, 0, 0, 1], [6, 1, 0, 0, 1],
                  [31, 1, 0, 0, 1]]
        a = self.entry("ramp", ramp, "float32", points)
        other = self.entry("far", np.zeros((40, 8, 8), np.float32), "float32", [[0, 0, 0, 0, 0]],
                           translation(20, 0, -4))
        _, img = self.render(self.multi_spec([a, other], sample_distance_mm=0.35))
        self.assertAlmostEqual(centre(img)[0], 255 * 0.1, delta=2.5)
        _, img = self.render(self.single_spec(a, sample_distance_mm=0.35))
        self.assertAlmostEqual(centre(img)[0], 255 * 0.25, delta=2.5)

    def test_each_volume_is_sampled_out_to_its_voxel_faces(self):
        # Box a's voxel centres span z 0..7; the bounding box starts at z = -3.9, so samples
        # are at -3.9 + 0.5 k. Inside the voxel faces (-0.5 .. 7.5) that is -0.4 .. 7.1, 16
        # samples; inside the voxel centres it would be 0.1 .. 6.6, 14 samples.
        a = 0.05
        box = self.box("a", [[0, 1, 1, 1, a]])
        other = self.box("far", [[0, 1, 1, 1, a]], translation(20, 0, -3.9), shape=(25, 8, 8))
        _, img = self.render(self.multi_spec([box, other]))
        self.assertAlmostEqual(centre(img)[0], 255 * (1 - (1 - a) ** (16 * 0.5)), delta=2.5)
        _, img = self.render(self.single_spec(box))
        self.assertAlmostEqual(centre(img)[0], 255 * (1 - (1 - a) ** (14 * 0.5)), delta=2.5)

    def test_rotated_translated_volume_is_not_clipped(self):
        # vtkMultiVolume::ComputeAABounds transforms a volume's far corner without its
        # translation. Rotate a cube so that this corner is its top and lift it 30 mm: with the
        # translation in the user matrix the top 4 mm fall outside the bounding box. The peer
        # puts it into the image origin; the cube's top row must match the one-volume render.
        v = np.ones(3) / math.sqrt(3)
        axis = np.cross(v, [0, 0, 1])
        axis /= np.linalg.norm(axis)
        angle = math.acos(v[2])
        k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        rot = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
        m = np.eye(4)
        m[:3, :3], m[:3, 3] = rot, [0, 0, 30]
        cube = self.box("cube", [[0, 1, 1, 1, 1]], [float(x) for x in m.ravel()])
        other = self.box("far", [[0, 0, 0, 0, 0]], translation(-20, 0, 0), shape=(4, 4, 4))
        centre_world = m[:3, 3] + rot @ [3.5, 3.5, 3.5]
        view = {"eye": list(centre_world + [0, -120, 0]), "target": list(centre_world),
                "up": [0, 0, 1], "fov_y_degrees": 12, "size": [64, 64]}
        _, single = self.render(self.single_spec(cube, **view))
        result, multi = self.render(self.multi_spec([cube, other], **view))
        self.assertEqual(result["mapping"]["volumes"][0]["image_origin_mm"],
                         [float(x) for x in rot.T @ m[:3, 3]])
        top = [int(np.where((img[..., 0] > 128).any(axis=1))[0].min()) for img in (single, multi)]
        # The multi-volume render reaches at least as high (its half-voxel shell adds a row).
        self.assertLessEqual(top[1], top[0], top)
        self.assertGreaterEqual(top[1], top[0] - 2, top)

    def test_lookup_warp_is_per_volume(self):
        # As test_lookup_tables_read_tf_at_the_stored_value, with a uint8 and an int16 volume
        # in one render: each volume has its own data range, tables and texture scale.
        def ramp_volume(name, vtype, lo, hi, v, half, m):
            vox = np.full((16, 8, 8), v, np.float64)
            vox[0, 0, 0], vox[15, 7, 7] = lo, hi
            points = [[lo, 0, 0, 0, 1], [v - half, 0, 0, 0, 1], [v + half, 1, 0, 0, 1],
                      [hi, 1, 0, 0, 1]]
            return self.entry(name, vox, vtype, points, m)

        vols = [ramp_volume("u8", "uint8", 0, 255, 128, 2, translation()),
                ramp_volume("i16", "int16", -1000, 1000, 900, 4, translation(12))]
        over = dict(SIDE_BY_SIDE, target=[9.5, 3.5, 7.5])
        result, img = self.render(self.multi_spec(vols, **over))
        widths = [v["lookup"]["table_widths"]["color"] for v in result["mapping"]["volumes"]]
        self.assertEqual(widths, [1024, 1024])
        row = img[16].astype(float)
        self.assertAlmostEqual(row[column_of(3.5)][0], 127.5, delta=2.5)
        self.assertAlmostEqual(row[column_of(15.5)][0], 127.5, delta=2.5)


class MultiVolumeResult(MultiCase):
    def test_fields_and_shader(self):
        vols = [self.box("a", [[0, 1, 0, 0, 0.5]]), self.box("b", [[0, 0, 1, 0, 0.5]])]
        path = self.write_spec(self.multi_spec(vols))
        rc, err, out_json, _ = self.run_peer(path, frames=2)
        self.assertEqual(rc, 0, err)
        with open(out_json) as f:
            result = json.load(f)
        self.assertIn("vtkMultiVolume", result["peer"])
        self.assertEqual(len(result["frame_ms"]), 2)
        mapping = result["mapping"]
        self.assertEqual(len(mapping["volumes"]), 2)
        self.assertEqual(mapping["multi_volume"], vtk_raycast.MULTI_VOLUME_MODEL)
        self.assertEqual(mapping["volumes"][1]["vtk_opacity_unit_distance"], 1.0)

        # The combination rule as VTK generates it: one over-operator per volume per step.
        # The dump makes a shader fail to compile on purpose; it runs in its own process so
        # that whatever VTK does after that cannot take the rest of the suite with it.
        shader = os.path.join(self.dir, "fs.txt")
        proc = subprocess.run([sys.executable, vtk_raycast.__file__, "--spec", path,
                               "--dump-shader", shader], capture_output=True, text=True,
                              timeout=60)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        with open(shader) as f:
            text = f.read()
        self.assertEqual(text.count("g_fragColor = (1.0f - g_fragColor.a) * g_srcColor + "
                                    "g_fragColor;"), 2)
        self.assertIn("texture3D(in_volume[1], texPos)", text)


if __name__ == "__main__":
    unittest.main()
