#!/usr/bin/python3
"""Peer renderer for Easel's raycasting benchmark: VTK 9.1 vtkGPUVolumeRayCastMapper.

Renders the volume, transfer function, camera and sample distance described by a spec file,
times N renders after K warm-up renders, and writes a JSON result and an 8-bit RGB PNG.

Run with Debian's Python under an X display (VTK needs one here; llvmpipe renders):

    LP_NUM_THREADS=2 xvfb-run -a /usr/bin/python3 tests/peers/vtk_raycast.py \
        --spec spec.json --out-json result.json --out-png image.png [--frames N] [--warmup K]

    ... --spec spec.json --dump-shader fs.txt   writes the fragment shader VTK builds for this
                                                spec (and renders nothing else)

LP_NUM_THREADS is taken from the caller's environment and never changed; it is echoed in the
result.

Spec (JSON object; every key is required unless marked optional):

    volume.raw             path of the raw voxels (relative paths are relative to the spec file);
                           x fastest, then y, then z; little-endian; no header.
    volume.dims            [nx, ny, nz], positive integers; the file must hold exactly
                           nx*ny*nz voxels.
    volume.type            "uint8" | "int16" | "uint16" | "float32".
    volume.voxel_to_world  16 numbers, a row-major 4x4 matrix taking the voxel index
                           (i, j, k, 1) to world millimetres; voxel centres sit at integer
                           indices. The last row must be 0 0 0 1. Its 3x3 part must have
                           orthogonal columns (rotation, reflection and per-axis spacing are
                           fine; shear is refused, see below).
    volume.rescale         optional, [slope, intercept], default [1, 0]; physical value =
                           stored * slope + intercept; slope != 0.
    transfer_function.points
                           [[value, r, g, b, a], ...], at least one point, value in PHYSICAL
                           units, r g b a in [0, 1]; piecewise linear between points, clamped
                           to the end points outside them. Equal values are allowed (a step).
    transfer_function.opacity_unit_distance
                           millimetres (> 0): a is the opacity of a slab this thick; a sample
                           step d gets 1 - (1 - a)^(d / unit).
    camera.eye, camera.target, camera.up
                           world millimetres, 3 numbers each; up must not be parallel to
                           target - eye (it is orthogonalised).
    camera.fov_y_degrees   vertical field of view of a perspective camera, in (0, 180).
    size                   [w, h] in pixels.
    sample_distance_mm     world-space distance between samples along a ray (> 0).
    shading                true | false. With shading, one headlight at the eye and the
                           material below (error comparisons are done unshaded).
    shading_material       optional {"ambient", "diffuse", "specular", "specular_power"},
                           default {0.2, 0.7, 0.2, 10}.
    background             [r, g, b] in [0, 1].
    interpolation          "linear" (trilinear) or "nearest".

Multi-volume spec: instead of volume + transfer_function, "volumes" is a list of 2 or more
objects, each with the volume.* keys above and its own "transfer_function" (points and
opacity_unit_distance):

    "volumes": [{"raw": ..., "dims": ..., "type": ..., "voxel_to_world": ..., "rescale": ...,
                 "transfer_function": {"points": ..., "opacity_unit_distance": ...}}, ...]

Camera, size, sample_distance_mm, background and interpolation are shared; shading must be
false (see below). Messages name the entry, e.g. 'volumes[1].transfer_function.points'. The
volumes render together through a vtkMultiVolume (one vtkVolume per mapper input port, in list
order). What VTK 9.1 does there differs from one volume (MULTI_VOLUME_MODEL, copied into the
result's mapping.multi_volume; the README has the details and the measurements):
  - The ray marches in the frame of the world axis-aligned box around all volumes, in world
    mm, on one lattice t_entry(box) + k*d shared by all volumes.
  - Each volume is sampled out to its voxel faces (not only its voxel centres) inside that box.
  - Where volumes overlap, each step composites volume 0's sample, then volume 1's, ... with
    the over operator; each volume's own opacity unit distance is honoured.
  - Its lighting mixes coordinate frames, so shading is refused (exit 2).
  - vtkMultiVolume's bounds drop a volume's translation at one corner; the peer puts each
    volume's translation into the image origin instead of the user matrix, which it handles.

Result JSON: peer, volume_count, vtk_version, frames, warmup, frame_ms (all timed frames),
median_ms, min_ms, mean_ms, renderer (GL_RENDERER), lp_num_threads, size, sample_distance_mm,
shading, rows ("top-first": the PNG's first row is the top of the view), and "mapping" (how
the spec was mapped onto VTK; with "volumes", one entry per volume plus "multi_volume"; see
tests/peers/README.md).

How the world frame is matched: VTK's GPU mapper marches in the vtkImageData's own coordinates
("dataset space": index * spacing + origin, before the vtkVolume matrix) with a unit ray
direction normalised there, so SetSampleDistance() and the opacity unit distance are dataset
units, not world units (vtkVolumeShaderComposer.h, BaseInit: g_dirStep = rayDir *
in_sampleDistance). A scaling user matrix would therefore change the world step per ray
direction. So voxel_to_world = [L | t] is split as L = R * diag(s): the image gets spacing s
(the column lengths of L) and origin 0, and the vtkVolume user matrix gets the rigid [R | t].
Dataset units are then millimetres and the world step is exactly sample_distance_mm. A
reflection (det R < 0) is folded into the data by reversing the x axis, so that R stays a
rotation. Sheared matrices cannot keep the step and are refused. With "volumes" each volume
gets the same split, except that its translation goes into the image origin (origin = R^T t,
user matrix [R | 0]) to keep clear of vtkMultiVolume's bounds bug.

Exit status: 0 on success; 2 for a bad command line, spec or raw file (the message names the
file and what is wrong); 3 when VTK reports an error or cannot render.
"""

import argparse
import json
import math
import os
import statistics
import sys
import time

import numpy as np

# Only vtkmodules.*: `import vtk` breaks vtkNrrdReader in this Python (platform notes), and
# keeping to the modules we need keeps start-up short.
from vtkmodules.vtkCommonCore import (
    vtkLogger,
    vtkMath,
    vtkOutputWindow,
    vtkStringOutputWindow,
    vtkVersion,
)
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderWindow,
    vtkRenderer,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.util import numpy_support
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL render window)
from vtkmodules.vtkRenderingVolume import vtkMultiVolume
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

PEER_NAME = "vtk-9.1 vtkGPUVolumeRayCastMapper"

VOXEL_TYPES = {"uint8": "<u1", "int16": "<i2", "uint16": "<u2", "float32": "<f4"}

# VTK normalises integer textures as if GL divided by 2^bits (vtkVolumeTexture::GetScaleAndBias:
# 1/(UCHAR_MAX+1), 2/(USHORT_MAX+1)), but GL's UNORM/SNORM divide by 2^bits - 1 (2^15 - 1).
# A stored value v is therefore looked up as v * factor (measured on uint8 by the tests).
NORMALISATION_SCALE = {"uint8": 256.0 / 255.0, "int16": 32768.0 / 32767.0,
                       "uint16": 65536.0 / 65535.0, "float32": 1.0}

# vtkOpenGLVolumeLookupTable: tables are at least this wide, powers of two, at most the GL limit.
MIN_TABLE_WIDTH = 1024
MAX_TABLE_WIDTH = 16384  # GL_MAX_TEXTURE_SIZE of llvmpipe

# What VTK 9.1 does with a vtkMultiVolume, as read from the fragment shader it builds
# (--dump-shader; generated by ShadingMultipleInputs and BaseInit in vtkVolumeShaderComposer.h)
# and from vtkMultiVolume::GetBounds, and as measured by test_vtk_raycast.py (MultiVolume*).
# Copied into the result's "mapping" so every multi-volume result says how it was made.
MULTI_VOLUME_MODEL = {
    "vtk_classes": "vtkMultiVolume holding one vtkVolume per port; one "
                   "vtkOpenGLGPUVolumeRayCastMapper with one input port per volume",
    "ray_space": "the bounding box's frame: world axes, translated to the box's min corner, so "
                 "the step is sample_distance_mm in world mm whatever each volume's spacing "
                 "or rotation (g_dirStep = rayDir * in_sampleDistance in the box's frame)",
    "bounding_box": "world axis-aligned box around the volumes' voxel-centre boxes. VTK 9.1's "
                    "vtkMultiVolume::ComputeAABounds transforms the far corner with w = 0, "
                    "dropping the volume's translation, which clips rotated volumes; the peer "
                    "puts each translation into the image origin (origin = R^T t, user matrix "
                    "[R | 0]), for which that corner is transformed correctly",
    "sample_lattice": "t_k = t_entry(bounding box) + k*d for k >= 1, one lattice for all "
                      "volumes: a volume behind the box's front face is sampled in the box's "
                      "phase, not from its own entry",
    "sample_region": "a volume is sampled where its texture coordinate is in [0, 1], i.e. out "
                     "to its voxel faces (index -1/2 .. n-1/2; the outer half voxel reads the "
                     "edge voxel), wherever that lies inside the bounding box; a single volume "
                     "is sampled only inside its voxel-centre box",
    "overlap": "at each step the volumes are composited one after another in port order, each "
               "with the front-to-back over operator (C += (1-A)*a_i*c_i, A += (1-A)*a_i, "
               "a_i already opacity-corrected): per step the alpha is 1 - prod(1 - a_i), and "
               "the colour weights put port 0 in front of port 1 within the step",
    "opacity_unit_distance": "per volume: each volume's opacity table is corrected with its "
                             "own unit distance and the shared sample distance",
    "lookup": "per volume: each volume has its own tables over its own data range and its own "
              "texture scale and bias; the peer's knot warp is applied per volume",
    "early_termination": "once per step, after all volumes, at alpha > 1 - 1/255",
    "shading": "refused: g_ldir[i] = normalize(g_lightPosObj[i] - ip_vertexPos) subtracts a "
               "point in the box's frame from one in volume i's frame",
}

DEFAULT_MATERIAL = {"ambient": 0.2, "diffuse": 0.7, "specular": 0.2, "specular_power": 10.0}


class InputError(Exception):
    """Bad command line, spec or data; the message names the file."""


class RenderError(Exception):
    """VTK failed to render."""


# ----------------------------------------------------------------------------------------------
# Spec parsing


def _get(obj, key, where, spec_path):
    if not isinstance(obj, dict) or key not in obj:
        raise InputError(f"{spec_path}: missing key '{where}{key}'")
    return obj[key]


def _numbers(value, count, name, spec_path):
    ok = isinstance(value, list) and len(value) == count and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)
        for x in value)
    if not ok:
        raise InputError(f"{spec_path}: '{name}' must be a list of {count} finite numbers")
    return [float(x) for x in value]


def _number(value, name, spec_path, positive=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{spec_path}: '{name}' must be a finite number")
    if positive and value <= 0:
        raise InputError(f"{spec_path}: '{name}' must be > 0, got {value}")
    return float(value)


def _load_json(spec_path):
    try:
        with open(spec_path, "r", encoding="utf-8") as f:
            spec = json.load(f)
    except FileNotFoundError:
        raise InputError(f"{spec_path}: no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{spec_path}: cannot read: {e}") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{spec_path}: not valid JSON: {e}") from None
    if not isinstance(spec, dict):
        raise InputError(f"{spec_path}: top level must be a JSON object")
    return spec


def parse_volume(vol, tf, vkey, tkey, spec_path):
    """One volume and its transfer function.

    vkey and tkey are the spec keys they came from ("volume" and "transfer_function", or
    "volumes[i]" and "volumes[i].transfer_function"), so every message names the exact key.
    """
    out = {"key": vkey}
    v, t = vkey + ".", tkey + "."
    raw = _get(vol, "raw", v, spec_path)
    if not isinstance(raw, str) or not raw:
        raise InputError(f"{spec_path}: '{v}raw' must be a non-empty path")
    out["raw"] = raw if os.path.isabs(raw) else os.path.join(
        os.path.dirname(os.path.abspath(spec_path)), raw)

    dims = _get(vol, "dims", v, spec_path)
    if not (isinstance(dims, list) and len(dims) == 3 and all(
            isinstance(d, int) and not isinstance(d, bool) and d > 0 for d in dims)):
        raise InputError(f"{spec_path}: '{v}dims' must be 3 positive integers")
    if min(dims) < 2:
        # VTK's point-data box spans voxel centres 0..n-1: one voxel has no extent.
        raise InputError(f"{spec_path}: '{v}dims' must be >= 2 on every axis, got {dims}")
    out["dims"] = dims

    vtype = _get(vol, "type", v, spec_path)
    if vtype not in VOXEL_TYPES:
        raise InputError(f"{spec_path}: '{v}type' must be one of {sorted(VOXEL_TYPES)}, "
                         f"got {vtype!r}")
    out["type"] = vtype

    m = np.array(_numbers(_get(vol, "voxel_to_world", v, spec_path), 16,
                          f"{v}voxel_to_world", spec_path)).reshape(4, 4)
    if not np.allclose(m[3], [0, 0, 0, 1], atol=1e-9):
        raise InputError(f"{spec_path}: '{v}voxel_to_world' last row must be 0 0 0 1")
    out["voxel_to_world"] = m

    rescale = _numbers(vol.get("rescale", [1.0, 0.0]), 2, f"{v}rescale", spec_path)
    if rescale[0] == 0:
        raise InputError(f"{spec_path}: '{v}rescale' slope must not be 0")
    out["rescale"] = rescale

    points = _get(tf, "points", t, spec_path)
    if not isinstance(points, list) or not points:
        raise InputError(f"{spec_path}: '{t}points' must be a non-empty list")
    parsed = []
    for n, p in enumerate(points):
        p = _numbers(p, 5, f"{t}points[{n}]", spec_path)
        if not all(0.0 <= c <= 1.0 for c in p[1:]):
            raise InputError(f"{spec_path}: '{t}points[{n}]' r g b a must be in [0, 1]")
        parsed.append(p)
    if any(parsed[n + 1][0] < parsed[n][0] for n in range(len(parsed) - 1)):
        raise InputError(f"{spec_path}: '{t}points' values must be non-decreasing")
    out["tf_points"] = parsed
    out["unit_distance"] = _number(_get(tf, "opacity_unit_distance", t, spec_path),
                                   f"{t}opacity_unit_distance", spec_path, positive=True)
    return out


def parse_view(spec, spec_path):
    """The keys every volume shares: camera, size, step, shading, background, interpolation."""
    out = {"path": spec_path}
    cam = _get(spec, "camera", "", spec_path)
    eye = np.array(_numbers(_get(cam, "eye", "camera.", spec_path), 3, "camera.eye", spec_path))
    target = np.array(_numbers(_get(cam, "target", "camera.", spec_path), 3, "camera.target",
                               spec_path))
    up = np.array(_numbers(_get(cam, "up", "camera.", spec_path), 3, "camera.up", spec_path))
    view = target - eye
    if np.linalg.norm(view) == 0:
        raise InputError(f"{spec_path}: 'camera.eye' and 'camera.target' coincide")
    if np.linalg.norm(up) == 0 or np.linalg.norm(np.cross(view, up)) <= 1e-9 * np.linalg.norm(
            view) * np.linalg.norm(up):
        raise InputError(f"{spec_path}: 'camera.up' is zero or parallel to the view direction")
    fov = _number(_get(cam, "fov_y_degrees", "camera.", spec_path), "camera.fov_y_degrees",
                  spec_path)
    if not 0 < fov < 180:
        raise InputError(f"{spec_path}: 'camera.fov_y_degrees' must be in (0, 180), got {fov}")
    out["camera"] = {"eye": eye, "target": target, "up": up, "fov_y": fov}

    size = _get(spec, "size", "", spec_path)
    if not (isinstance(size, list) and len(size) == 2 and all(
            isinstance(s, int) and not isinstance(s, bool) and 0 < s <= 16384 for s in size)):
        raise InputError(f"{spec_path}: 'size' must be 2 integers in [1, 16384]")
    out["size"] = size

    out["sample_distance"] = _number(_get(spec, "sample_distance_mm", "", spec_path),
                                     "sample_distance_mm", spec_path, positive=True)

    shading = _get(spec, "shading", "", spec_path)
    if not isinstance(shading, bool):
        raise InputError(f"{spec_path}: 'shading' must be true or false")
    out["shading"] = shading
    material = dict(DEFAULT_MATERIAL)
    given = spec.get("shading_material", {})
    if not isinstance(given, dict) or any(k not in DEFAULT_MATERIAL for k in given):
        raise InputError(f"{spec_path}: 'shading_material' keys must be among "
                         f"{sorted(DEFAULT_MATERIAL)}")
    for k, v in given.items():
        material[k] = _number(v, f"shading_material.{k}", spec_path)
    out["material"] = material

    bg = _numbers(_get(spec, "background", "", spec_path), 3, "background", spec_path)
    if not all(0.0 <= c <= 1.0 for c in bg):
        raise InputError(f"{spec_path}: 'background' components must be in [0, 1]")
    out["background"] = bg

    interp = _get(spec, "interpolation", "", spec_path)
    if interp not in ("linear", "nearest"):
        raise InputError(f"{spec_path}: 'interpolation' must be \"linear\" or \"nearest\", "
                         f"got {interp!r}")
    out["interpolation"] = interp
    return out


def parse_volumes(volumes, spec_path):
    """The "volumes" list of a multi-volume spec: 2 or more entries, each a volume object
    that carries its own "transfer_function"."""
    if not isinstance(volumes, list):
        raise InputError(f"{spec_path}: 'volumes' must be a list of volume objects")
    if len(volumes) < 2:
        raise InputError(f"{spec_path}: 'volumes' must hold at least 2 volumes, got "
                         f"{len(volumes)} (give one volume as 'volume' and "
                         "'transfer_function' instead)")
    out = []
    for n, vol in enumerate(volumes):
        key = f"volumes[{n}]"
        if not isinstance(vol, dict):
            raise InputError(f"{spec_path}: '{key}' must be a JSON object")
        tf = _get(vol, "transfer_function", key + ".", spec_path)
        out.append(parse_volume(vol, tf, key, key + ".transfer_function", spec_path))
    return out


def load_spec(spec_path):
    """The parsed spec. A single-volume spec is one flat dict (view keys + volume keys); a
    multi-volume spec has the view keys and "volumes", a list of such flat dicts."""
    spec = _load_json(spec_path)
    if "volumes" in spec:
        for single in ("volume", "transfer_function"):
            if single in spec:
                raise InputError(f"{spec_path}: give either 'volumes' or 'volume' + "
                                 f"'transfer_function', not both (found '{single}')")
        # Parse the volumes first: their keys are the ones a caller is most likely to get
        # wrong, and an error there should not hide behind a shared one.
        volumes = parse_volumes(spec["volumes"], spec_path)
        out = parse_view(spec, spec_path)
        if out["shading"]:
            raise InputError(
                f"{spec_path}: 'shading' must be false with 'volumes': VTK 9.1's multi-volume "
                "shader computes each volume's light and view directions from the eye in that "
                "volume's frame minus the ray entry point in the bounding box's frame "
                "(g_ldir[i] = normalize(g_lightPosObj[i] - ip_vertexPos)), so its lighting is "
                "wrong for any volume whose frame differs from the box's")
        out["volumes"] = [{**out, **vol} for vol in volumes]
        return out
    vol = _get(spec, "volume", "", spec_path)
    tf = _get(spec, "transfer_function", "", spec_path)
    volume = parse_volume(vol, tf, "volume", "transfer_function", spec_path)
    out = parse_view(spec, spec_path)
    out.update(volume)
    return out


# ----------------------------------------------------------------------------------------------
# Volume and frame


def load_voxels(spec):
    """The voxels as a (nz, ny, nx) array, so that a C-order ravel is x fastest."""
    path, (nx, ny, nz) = spec["raw"], spec["dims"]
    dtype = np.dtype(VOXEL_TYPES[spec["type"]])
    expected = nx * ny * nz * dtype.itemsize
    try:
        actual = os.path.getsize(path)
    except FileNotFoundError:
        raise InputError(f"{path}: no such file ({spec.get('key', 'volume')}.raw)") from None
    except OSError as e:
        raise InputError(f"{path}: cannot stat: {e}") from None
    if actual != expected:
        raise InputError(f"{path}: holds {actual} bytes, dims {spec['dims']} of {spec['type']} "
                         f"need {expected}")
    try:
        data = np.fromfile(path, dtype=dtype)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e}") from None
    data = data.reshape(nz, ny, nx)
    if spec["type"] == "float32" and not np.all(np.isfinite(data)):
        raise InputError(f"{path}: contains NaN or infinite voxels")
    return data


def split_frame(m, dims, spec_path, key="volume"):
    """voxel_to_world -> (spacing, rigid 4x4 user matrix, flip_x).

    Data coordinates are index * spacing, so the rigid user matrix keeps lengths and VTK's
    dataset-space sample distance is a world-space one.
    """
    lin = m[:3, :3]
    spacing = np.linalg.norm(lin, axis=0)
    if np.any(spacing <= 0):
        raise InputError(f"{spec_path}: '{key}.voxel_to_world' has a zero column")
    rot = lin / spacing
    if not np.allclose(rot.T @ rot, np.eye(3), atol=1e-6):
        raise InputError(f"{spec_path}: '{key}.voxel_to_world' has non-orthogonal axes "
                         "(shear); VTK's sample distance is in dataset units, so its world "
                         "step could not be kept equal to sample_distance_mm")
    trans = m[:3, 3].copy()
    flip_x = bool(np.linalg.det(rot) < 0)
    if flip_x:
        # i' = nx-1-i: world = L*F*i' + L[:,0]*(nx-1) + t, and R*F is a proper rotation.
        trans = trans + lin[:, 0] * (dims[0] - 1)
        rot = rot.copy()
        rot[:, 0] = -rot[:, 0]
    user = np.eye(4)
    user[:3, :3] = rot
    user[:3, 3] = trans
    return spacing, user, flip_x


def build_image(voxels, spacing, flip_x, origin=(0.0, 0.0, 0.0)):
    if flip_x:
        voxels = voxels[:, :, ::-1]
    nz, ny, nx = voxels.shape
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*[float(s) for s in spacing])
    image.SetOrigin(*[float(o) for o in origin])
    flat = np.ascontiguousarray(voxels).ravel(order="C")
    array = numpy_support.numpy_to_vtk(flat, deep=1)
    array.SetName("scalars")
    image.GetPointData().SetScalars(array)
    return image


def table_width(func, lo, hi):
    """The width VTK 9.1 gives the lookup texture of func over the data range [lo, hi]."""
    ideal = vtkMath.NearestPowerOfTwo(max(1, func.EstimateMinNumberOfSamples(lo, hi)))
    return max(MIN_TABLE_WIDTH, ideal) if ideal <= MAX_TABLE_WIDTH else MAX_TABLE_WIDTH


class LookupWarp:
    """Where to put TF knots so that VTK's lookup tables return TF(v) for a stored value v.

    VTK samples a TF at N points x_i = lo + i*R/(N-1) over the data range [lo, lo+R], stores
    them in an N-texel texture with linear filtering, and reads it at u = (k*v - lo)/R (k from
    NORMALISATION_SCALE). Texel i's centre is read at v_i = (lo + (i+0.5)*R/N)/k, so a knot at
    stored value x must go to A(x) = lo + ((k*x - lo)*N - R/2)/(N-1): texel i then holds
    TF(v_i) and the texture filter interpolates between those exactly. Without this, VTK's
    lookup is off by up to R/(2(N-1)) (about 3 HU over a 6000 HU range) plus (k-1)*v (up to one
    stored unit for uint8).
    """

    def __init__(self, lo, hi, k, enabled=True):
        self.lo, self.range, self.k = lo, hi - lo, k
        self.enabled = enabled and hi > lo

    def __call__(self, x, width):
        if not self.enabled:
            return x
        n = width
        return self.lo + ((self.k * x - self.lo) * n - 0.5 * self.range) / (n - 1)


def _fill_function(func, knots, warp, width, add):
    func.RemoveAllPoints()
    for x, values in knots:
        add(func, warp(x, width), values)


def _build_function(func, knots, warp, lo, hi, add):
    """Fills func with warped knots; the width depends on the knots, so iterate to a fixpoint."""
    width = MIN_TABLE_WIDTH
    for _ in range(4):
        _fill_function(func, knots, warp, width, add)
        new_width = table_width(func, lo, hi)
        if new_width == width:
            return width
        width = new_width
    _fill_function(func, knots, warp, width, add)
    return width


def build_property(spec, data_range, compensate=True):
    slope, intercept = spec["rescale"]
    lo, hi = data_range
    warp = LookupWarp(lo, hi, NORMALISATION_SCALE[spec["type"]], compensate)
    stored = [((value - intercept) / slope, (r, g, b, a))
              for value, r, g, b, a in spec["tf_points"]]
    stored.sort(key=lambda knot: knot[0])  # a negative slope reverses the order
    # VTK replaces a knot added at an existing value, which would lose a step. Nudge repeats
    # apart by a fraction of the data range that keeps VTK's table within the GL limit
    # (16384 texels): the step is then as sharp as the table can hold.
    nudge = (hi - lo) / 12000.0 if hi > lo else 1e-6
    for n in range(1, len(stored)):
        if stored[n][0] <= stored[n - 1][0]:
            stored[n] = (stored[n - 1][0] + nudge, stored[n][1])
    color = vtkColorTransferFunction()
    opacity = vtkPiecewiseFunction()
    color.SetClamping(1)
    opacity.SetClamping(1)
    color_width = _build_function(color, stored, warp, lo, hi,
                                  lambda f, x, v: f.AddRGBPoint(x, v[0], v[1], v[2]))
    opacity_width = _build_function(opacity, stored, warp, lo, hi,
                                    lambda f, x, v: f.AddPoint(x, v[3]))
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(spec["unit_distance"])
    if spec["interpolation"] == "linear":
        prop.SetInterpolationTypeToLinear()
    else:
        prop.SetInterpolationTypeToNearest()
    prop.SetShade(1 if spec["shading"] else 0)
    mat = spec["material"]
    prop.SetAmbient(mat["ambient"])
    prop.SetDiffuse(mat["diffuse"])
    prop.SetSpecular(mat["specular"])
    prop.SetSpecularPower(mat["specular_power"])
    info = {"data_range": [float(lo), float(hi)], "normalisation_scale": warp.k,
            "tf_knots_warped": warp.enabled,
            "table_widths": {"color": color_width, "opacity": opacity_width}}
    return prop, info


def build_mapper(spec):
    mapper = vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetBlendModeToComposite()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.LockSampleDistanceToInputSpacingOff()
    mapper.SetSampleDistance(spec["sample_distance"])
    mapper.SetImageSampleDistance(1.0)
    mapper.UseJitteringOff()
    return mapper


class VolumePart:
    """One volume of a spec as VTK data: image, vtkVolume (property + user matrix), mapping.

    translation_in_origin moves the translation of the rigid part from the user matrix into
    the image origin (origin = R^T t, user matrix [R | 0]): the same world frame, but the one
    VTK 9.1's vtkMultiVolume computes correct bounds for (see MULTI_VOLUME_MODEL["bounds"]).
    """

    def __init__(self, vspec, compensate_lookup, translation_in_origin=False):
        self.spec = vspec
        self.spacing, user, self.flip_x = split_frame(
            vspec["voxel_to_world"], vspec["dims"], vspec["path"], vspec["key"])
        voxels = load_voxels(vspec)
        data_range = (float(voxels.min()), float(voxels.max()))
        self.origin = np.zeros(3)
        if translation_in_origin:
            self.origin = user[:3, :3].T @ user[:3, 3]
            user = user.copy()
            user[:3, 3] = 0.0
        self.image = build_image(voxels, self.spacing, self.flip_x, self.origin)
        self.matrix = vtkMatrix4x4()
        for r in range(4):
            for c in range(4):
                self.matrix.SetElement(r, c, float(user[r, c]))
        self.volume = vtkVolume()
        prop, self.lookup = build_property(vspec, data_range, compensate_lookup)
        self.volume.SetProperty(prop)
        # In a vtkMultiVolume too, each member's transform is its own matrix (UserMatrix
        # here); the multi-volume's matrix is VTK's, a translation of the bounding box.
        self.volume.SetUserMatrix(self.matrix)

    def mapping(self):
        return {
            "image_spacing_mm": [float(s) for s in self.spacing],
            "image_origin_mm": [float(o) for o in self.origin],
            "x_axis_reversed": self.flip_x,
            "vtk_opacity_unit_distance": self.spec["unit_distance"],
            "lookup": self.lookup,
        }


class Scene:
    def __init__(self, spec, compensate_lookup=True):
        self.spec = spec
        mapper = build_mapper(spec)
        if "volumes" in spec:
            self.parts = [VolumePart(v, compensate_lookup, translation_in_origin=True)
                          for v in spec["volumes"]]
            # One mapper with one input port per volume, rendered through a vtkMultiVolume
            # that holds the member vtkVolumes on the same ports. The members get no mapper.
            self.volume = vtkMultiVolume()
            for port, part in enumerate(self.parts):
                mapper.SetInputDataObject(port, part.image)
                self.volume.SetVolume(part.volume, port)
            self.volume.SetMapper(mapper)
        else:
            self.parts = [VolumePart(spec, compensate_lookup)]
            self.volume = self.parts[0].volume
            mapper.SetInputData(self.parts[0].image)
            self.volume.SetMapper(mapper)

        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*spec["background"])
        self.renderer.AddVolume(self.volume)
        cam = self.renderer.GetActiveCamera()
        c = spec["camera"]
        cam.SetPosition(*c["eye"])
        cam.SetFocalPoint(*c["target"])
        cam.SetViewUp(*c["up"])
        cam.OrthogonalizeViewUp()
        cam.SetViewAngle(c["fov_y"])
        self.renderer.ResetCameraClippingRange()

        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetSize(*spec["size"])
        self.window.AddRenderer(self.renderer)

    def gl_renderer(self):
        caps = self.window.ReportCapabilities() or ""
        for line in caps.splitlines():
            if line.lower().startswith("opengl renderer string:"):
                return line.split(":", 1)[1].strip()
        return "unknown"

    def render(self):
        self.window.Render()
        self.window.WaitForCompletion()

    def rgb_top_first(self):
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ShouldRerenderOff()
        grab.ReadFrontBufferOff()
        grab.Update()
        out = grab.GetOutput()
        w, h, _ = out.GetDimensions()
        rgb = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, 3)
        # vtkImageData rows run bottom-up (GL); flip for a top-first view.
        return np.ascontiguousarray(rgb[::-1]), out


def write_png(image_data, path):
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image_data)
    writer.Write()
    if writer.GetErrorCode() != 0 or not os.path.isfile(path):
        raise InputError(f"{path}: cannot write PNG")


# ----------------------------------------------------------------------------------------------


class VtkErrors:
    """Collects VTK's error and warning text instead of letting it scroll past."""

    def __init__(self):
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        # VTK 9.1 also copies every message to stderr through its logger; the output window
        # is the one place we read them from, and RenderError prints them.
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)

    def warnings(self):
        text = self.window.GetOutput() or ""
        return [block.strip() for block in text.split("\n\n") if "Warning" in block]

    def check(self, when):
        text = self.window.GetOutput() or ""
        if "ERROR" in text:
            raise RenderError(f"VTK reported an error {when}:\n{text.strip()}")


def dump_shader(args):
    """Writes the fragment shader VTK 9.1 generates for the spec.

    VTK 9.1 has no public way to read the program it assembled, but it prints the numbered
    source when a shader fails to compile; a replacement that adds an #error produces that.
    """
    errors = VtkErrors()
    spec = load_spec(args.spec)
    scene = Scene(spec)
    scene.volume.GetShaderProperty().AddFragmentShaderReplacement(
        "//VTK::Base::Dec", True, "//VTK::Base::Dec\n#error easel_dump_requested\n", False)
    scene.window.Render()
    text = errors.window.GetOutput() or ""
    start = text.find("1: #version")
    end = text.find("\nERROR", start)
    if start < 0 or end < 0 or "easel_dump_requested" not in text[start:end]:
        raise RenderError("could not capture the fragment shader from VTK's output")
    try:
        with open(args.dump_shader, "w", encoding="utf-8") as f:
            f.write(text[start:end].rstrip() + "\n")
    except OSError as e:
        raise InputError(f"{args.dump_shader}: cannot write: {e}") from None


def mapping_of(scene):
    """How the spec was put into VTK, for the result JSON."""
    spec = scene.spec
    if "volumes" not in spec:
        part = scene.parts[0]
        return {
            "image_spacing_mm": [float(s) for s in part.spacing],
            "x_axis_reversed": part.flip_x,
            "vtk_sample_distance": spec["sample_distance"],
            "vtk_opacity_unit_distance": spec["unit_distance"],
            "lookup": part.lookup,
            "jittering": False,
            "first_sample": "one step past the entry into the voxel-centre box",
            "early_termination_alpha": 1.0 - 1.0 / 255.0,
            "material": spec["material"] if spec["shading"] else None,
        }
    return {
        "volumes": [part.mapping() for part in scene.parts],
        "vtk_sample_distance": spec["sample_distance"],
        "jittering": False,
        "early_termination_alpha": 1.0 - 1.0 / 255.0,
        "material": None,
        "multi_volume": MULTI_VOLUME_MODEL,
    }


def run(args):
    errors = VtkErrors()
    spec = load_spec(args.spec)
    scene = Scene(spec, compensate_lookup=not args.raw_lookup)

    if not scene.volume.GetMapper().IsRenderSupported(scene.window, scene.volume.GetProperty()):
        raise RenderError("vtkGPUVolumeRayCastMapper reports rendering unsupported on "
                          f"{scene.gl_renderer()}")
    for _ in range(args.warmup):
        scene.render()
    errors.check("during warm-up")
    times = []
    for _ in range(args.frames):
        t0 = time.perf_counter()
        scene.render()
        times.append((time.perf_counter() - t0) * 1000.0)
    errors.check("during timed frames")

    _, image_data = scene.rgb_top_first()
    errors.check("reading back the image")
    write_png(image_data, args.out_png)

    result = {
        "peer": PEER_NAME + (" + vtkMultiVolume" if "volumes" in spec else ""),
        "volume_count": len(scene.parts),
        "vtk_version": vtkVersion.GetVTKVersion(),
        "frames": args.frames,
        "warmup": args.warmup,
        "frame_ms": [round(t, 3) for t in times],
        "median_ms": round(statistics.median(times), 3),
        "min_ms": round(min(times), 3),
        "mean_ms": round(statistics.fmean(times), 3),
        "renderer": scene.gl_renderer(),
        "lp_num_threads": os.environ.get("LP_NUM_THREADS"),
        "size": spec["size"],
        "sample_distance_mm": spec["sample_distance"],
        "shading": spec["shading"],
        "rows": "top-first",
        "mapping": mapping_of(scene),
        "vtk_warnings": errors.warnings(),
    }
    write_result(result, args.out_json)
    return result


def write_result(result, path):
    """The peer's result JSON (read back by the C++ benchmark), or an InputError naming it."""
    try:
        with open(path, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=1)
            f.write("\n")
    except OSError as e:
        raise InputError(f"{path}: cannot write: {e}") from None


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--spec", required=True, help="benchmark spec JSON")
    p.add_argument("--out-json", help="timing result JSON to write")
    p.add_argument("--out-png", help="8-bit RGB PNG of the final frame")
    p.add_argument("--raw-lookup", action="store_true",
                   help="hand VTK the TF knots unchanged (VTK's own lookup offsets stay in)")
    p.add_argument("--dump-shader", help="write VTK's fragment shader for the spec and stop")
    p.add_argument("--frames", type=int, default=10, help="timed renders (default 10)")
    p.add_argument("--warmup", type=int, default=2, help="untimed renders first (default 2)")
    args = p.parse_args(argv)
    if args.dump_shader is None and (args.out_json is None or args.out_png is None):
        p.error("--out-json and --out-png are required (unless --dump-shader)")
    if args.frames < 1:
        p.error("--frames must be >= 1")
    if args.warmup < 1:
        # The first render compiles shaders and uploads the 3D texture; never time it.
        p.error("--warmup must be >= 1")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        if args.dump_shader is not None:
            dump_shader(args)
            return 0
        result = run(args)
    except InputError as e:
        print(f"vtk_raycast: error: {e}", file=sys.stderr)
        return 2
    except RenderError as e:
        print(f"vtk_raycast: error: {e}", file=sys.stderr)
        return 3
    print(f"{result['peer']}: median {result['median_ms']} ms, min {result['min_ms']} ms, "
          f"mean {result['mean_ms']} ms over {result['frames']} frames on "
          f"{result['renderer']} (LP_NUM_THREADS={result['lp_num_threads']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
