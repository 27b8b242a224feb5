#!/usr/bin/python3
"""Peer renderer for Easel's A-buffer benchmark: VTK 9.1 dual depth peeling of translucent meshes,
with an optional volume through vtkGPUVolumeRayCastMapper peeled along with them.

Renders the meshes (and volume) of a spec, times N renders along the spec's camera path after K
warm-up renders, and writes a JSON result and an 8-bit RGB PNG of the reference camera's view
(read back when the path reaches it, else rendered once more at the end).

Run with Debian's Python under an X display (VTK needs one here; llvmpipe renders), as
vtk_raycast.py is run:

    LP_NUM_THREADS=2 xvfb-run -a /usr/bin/python3 tests/peers/vtk_depth_peeling.py \
        --spec spec.json --out-json result.json --out-png image.png [--frames N] [--warmup K]

Spec (JSON object): the view keys of vtk_raycast.py (camera, size, sample_distance_mm, shading,
shading_material, background, interpolation; the camera is the reference camera, the one the
PNG shows), optionally its "volume" and "transfer_function" keys (same meaning, same frame
mapping: this script uses vtk_raycast.py's code for them), and:

    meshes            [{"obj": path, "colour": [r, g, b], "opacity": a}, ...], at least one;
                      Wavefront OBJ files with "v" and triangular "f" lines, world (LPS) mm;
                      relative paths are relative to the spec file.
    mesh_shading      optional {"ambient", "diffuse"}, default {0.25, 0.75}: Easel's headlight
                      Lambert on face normals, two-sided (fusion/render/mesh_hit.h, shadeMesh).
    cameras           optional list of camera objects (keys as "camera"): the path the timed
                      frames follow (frame i uses cameras[i % len]); default: "camera" only.
    depth_peeling     optional {"max_peels": 0, "occlusion_ratio": 0.0}: VTK's
                      SetMaximumNumberOfPeels and SetOcclusionRatio (0: peel until a pass
                      writes no pixel, i.e. exact). max_peels 0 means no limit. VTK 9.1's
                      vtkRenderer documents 0 as "no limit", but vtkDualDepthPeelingPass stops
                      once CurrentPeel >= MaximumNumberOfPeels, so 0 peels nothing past the
                      initial layers (measured: a 859-deep cluster took 6 ms, not 2.8 s, and
                      lost its inner layers). The peer passes UNLIMITED_PEELS for 0 instead.

How the meshes are drawn: vtkOBJReader -> vtkPolyDataMapper -> vtkActor with the mesh colour,
opacity, ambient and diffuse as given, specular 0 and flat interpolation (no normals are
given, so VTK's OpenGL2 mapper takes face normals from screen-space derivatives), two-sided
lighting and VTK's automatic headlight (directional, along the view direction; Easel's uses
each pixel's ray direction, which differs off-centre in a perspective view). The renderer has
SetUseDepthPeeling(1), SetUseDepthPeelingForVolumes(1) when there is a volume, the window
alpha bit planes and no multisampling, as VTK requires for depth peeling; whether VTK used
dual depth peeling (IsDualDepthPeelingSupported, which decides between vtkDualDepthPeelingPass
and vtkDepthPeelingPass) is reported as depth_peeling.pass.

Result JSON: peer, vtk_version, frames, warmup, frame_ms (all timed frames), median_ms, min_ms,
mean_ms, renderer (GL_RENDERER), lp_num_threads, size, meshes, triangles, volume (true/false),
depth_peeling {pass, used (GetLastRenderingUsedDepthPeeling), max_peels,
vtk_maximum_number_of_peels (what VTK was given), occlusion_ratio, volumes}, rows ("top-first"), vtk_warnings, and "mapping" (the volume's, as vtk_raycast.py
reports it, or null).

Exit status: 0 on success; 2 for a bad command line, spec or input file (the message names the
file and what is wrong); 3 when VTK reports an error or cannot render.
"""

import argparse
import os
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_raycast  # noqa: E402
from vtk_raycast import InputError, RenderError  # noqa: E402

from vtkmodules.vtkCommonCore import vtkVersion  # noqa: E402
from vtkmodules.vtkIOGeometry import vtkOBJReader  # noqa: E402
from vtkmodules.vtkRenderingCore import (  # noqa: E402
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderer,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: E402,F401  (registers the OpenGL render window)

PEER_NAME = "vtk-9.1 dual depth peeling"
DEFAULT_MESH_SHADING = {"ambient": 0.25, "diffuse": 0.75}
DEFAULT_PEELING = {"max_peels": 0, "occlusion_ratio": 0.0}
# What "max_peels": 0 becomes: more passes than any pixel needs (each peels two layers), so
# peeling ends when a pass writes no pixel (occlusion ratio 0).
UNLIMITED_PEELS = 1 << 20


def _resolve(path, spec_path):
    return path if os.path.isabs(path) else os.path.join(
        os.path.dirname(os.path.abspath(spec_path)), path)


def parse_camera(cam, key, spec_path):
    """A camera object (vtk_raycast.py's keys) as {eye, target, up, fov_y}."""
    view = vtk_raycast.parse_view(
        {"camera": cam, "size": [1, 1], "sample_distance_mm": 1.0, "shading": False,
         "background": [0, 0, 0], "interpolation": "linear"}, f"{spec_path} ({key})")
    return view["camera"]


def parse_meshes(spec, spec_path):
    meshes = spec.get("meshes")
    if not isinstance(meshes, list) or not meshes:
        raise InputError(f"{spec_path}: 'meshes' must be a non-empty list")
    out = []
    for n, m in enumerate(meshes):
        key = f"meshes[{n}]"
        if not isinstance(m, dict):
            raise InputError(f"{spec_path}: '{key}' must be a JSON object")
        obj = vtk_raycast._get(m, "obj", key + ".", spec_path)
        if not isinstance(obj, str) or not obj:
            raise InputError(f"{spec_path}: '{key}.obj' must be a non-empty path")
        obj = _resolve(obj, spec_path)
        if not os.path.isfile(obj):
            raise InputError(f"{obj}: no such file ({key}.obj)")
        colour = vtk_raycast._numbers(vtk_raycast._get(m, "colour", key + ".", spec_path), 3,
                                      key + ".colour", spec_path)
        opacity = vtk_raycast._number(vtk_raycast._get(m, "opacity", key + ".", spec_path),
                                      key + ".opacity", spec_path)
        if not all(0.0 <= c <= 1.0 for c in colour + [opacity]):
            raise InputError(f"{spec_path}: '{key}' colour and opacity must be in [0, 1]")
        out.append({"obj": obj, "colour": colour, "opacity": opacity})
    return out


def load_spec(spec_path):
    spec = vtk_raycast._load_json(spec_path)
    out = vtk_raycast.parse_view(spec, spec_path)
    if ("volume" in spec) != ("transfer_function" in spec):
        raise InputError(f"{spec_path}: give both 'volume' and 'transfer_function', or neither")
    if "volumes" in spec:
        raise InputError(f"{spec_path}: 'volumes' (several volumes) is not supported here")
    out["volume_spec"] = None
    if "volume" in spec:
        vol = vtk_raycast.parse_volume(spec["volume"], spec["transfer_function"], "volume",
                                       "transfer_function", spec_path)
        out["volume_spec"] = {**out, **vol}
    out["meshes"] = parse_meshes(spec, spec_path)
    shading = dict(DEFAULT_MESH_SHADING)
    given = spec.get("mesh_shading", {})
    if not isinstance(given, dict) or any(k not in DEFAULT_MESH_SHADING for k in given):
        raise InputError(f"{spec_path}: 'mesh_shading' keys must be among "
                         f"{sorted(DEFAULT_MESH_SHADING)}")
    for k, v in given.items():
        shading[k] = vtk_raycast._number(v, f"mesh_shading.{k}", spec_path)
    out["mesh_shading"] = shading
    cams = spec.get("cameras", [spec["camera"]])
    if not isinstance(cams, list) or not cams:
        raise InputError(f"{spec_path}: 'cameras' must be a non-empty list of cameras")
    out["cameras"] = [parse_camera(c, f"cameras[{n}]", spec_path) for n, c in enumerate(cams)]
    peeling = dict(DEFAULT_PEELING)
    given = spec.get("depth_peeling", {})
    if not isinstance(given, dict) or any(k not in DEFAULT_PEELING for k in given):
        raise InputError(f"{spec_path}: 'depth_peeling' keys must be among "
                         f"{sorted(DEFAULT_PEELING)}")
    peeling.update(given)
    if not (isinstance(peeling["max_peels"], int) and peeling["max_peels"] >= 0):
        raise InputError(f"{spec_path}: 'depth_peeling.max_peels' must be an integer >= 0")
    peeling["occlusion_ratio"] = vtk_raycast._number(
        peeling["occlusion_ratio"], "depth_peeling.occlusion_ratio", spec_path)
    if not 0.0 <= peeling["occlusion_ratio"] < 1.0:
        raise InputError(f"{spec_path}: 'depth_peeling.occlusion_ratio' must be in [0, 1)")
    out["depth_peeling"] = peeling
    return out


class Scene:
    def __init__(self, spec):
        self.spec = spec
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(*spec["background"])
        self.renderer.SetTwoSidedLighting(1)
        self.renderer.SetUseDepthPeeling(1)
        self.max_peels = spec["depth_peeling"]["max_peels"] or UNLIMITED_PEELS
        self.renderer.SetMaximumNumberOfPeels(self.max_peels)
        self.renderer.SetOcclusionRatio(spec["depth_peeling"]["occlusion_ratio"])
        self.triangles = 0
        shading = spec["mesh_shading"]
        for m in spec["meshes"]:
            reader = vtkOBJReader()
            reader.SetFileName(m["obj"])
            reader.Update()
            poly = reader.GetOutput()
            if poly.GetNumberOfPolys() == 0:
                raise InputError(f"{m['obj']}: no triangles read")
            self.triangles += poly.GetNumberOfPolys()
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(poly)
            mapper.ScalarVisibilityOff()
            actor = vtkActor()
            actor.SetMapper(mapper)
            prop = actor.GetProperty()
            prop.SetColor(*m["colour"])
            prop.SetOpacity(m["opacity"])
            prop.SetAmbient(shading["ambient"])
            prop.SetDiffuse(shading["diffuse"])
            prop.SetSpecular(0.0)
            prop.SetInterpolationToFlat()
            prop.BackfaceCullingOff()
            self.renderer.AddActor(actor)
        self.part = None
        if spec["volume_spec"] is not None:
            self.part = vtk_raycast.VolumePart(spec["volume_spec"], compensate_lookup=True)
            mapper = vtk_raycast.build_mapper(spec["volume_spec"])
            mapper.SetInputData(self.part.image)
            self.part.volume.SetMapper(mapper)
            self.renderer.AddVolume(self.part.volume)
            self.renderer.SetUseDepthPeelingForVolumes(True)

        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetMultiSamples(0)
        self.window.SetAlphaBitPlanes(1)
        self.window.SetSize(*spec["size"])
        self.window.AddRenderer(self.renderer)
        self.set_camera(spec["camera"])

    def set_camera(self, c):
        cam = self.renderer.GetActiveCamera()
        cam.SetPosition(*c["eye"])
        cam.SetFocalPoint(*c["target"])
        cam.SetViewUp(*c["up"])
        cam.OrthogonalizeViewUp()
        cam.SetViewAngle(c["fov_y"])
        self.renderer.ResetCameraClippingRange()

    def render(self):
        self.window.Render()
        self.window.WaitForCompletion()


def same_camera(a, b):
    return (all(np.allclose(a[k], b[k], rtol=1e-12, atol=1e-9) for k in ("eye", "target", "up"))
            and a["fov_y"] == b["fov_y"])


def run(args):
    errors = vtk_raycast.VtkErrors()
    spec = load_spec(args.spec)
    scene = Scene(spec)
    if scene.part is not None and not scene.part.volume.GetMapper().IsRenderSupported(
            scene.window, scene.part.volume.GetProperty()):
        raise RenderError("vtkGPUVolumeRayCastMapper reports rendering unsupported")
    for _ in range(args.warmup):
        scene.render()
    # vtkOpenGLRenderer builds a vtkDualDepthPeelingPass when this holds, else the standard
    # vtkDepthPeelingPass (DeviceRenderTranslucentPolygonalGeometry); it needs the context.
    pass_used = ("dual" if scene.renderer.IsDualDepthPeelingSupported() else
                 "standard (dual depth peeling not supported)")
    errors.check("during warm-up")
    times = []
    cams = spec["cameras"]
    image_data = None
    for i in range(args.frames):
        cam = cams[i % len(cams)]
        scene.set_camera(cam)
        t0 = time.perf_counter()
        scene.render()
        times.append((time.perf_counter() - t0) * 1000.0)
        if image_data is None and same_camera(cam, spec["camera"]):
            # The reference view came up on the path: read it back (untimed) rather than
            # render it again at the end (a deep scene's frame takes seconds on llvmpipe).
            # vtk_raycast.Scene's read-back uses only .window.
            image_data = vtk_raycast.Scene.rgb_top_first(scene)[1]
            used = bool(scene.renderer.GetLastRenderingUsedDepthPeeling())
    errors.check("during timed frames")
    if image_data is None:
        scene.set_camera(spec["camera"])
        scene.render()
        used = bool(scene.renderer.GetLastRenderingUsedDepthPeeling())
        image_data = vtk_raycast.Scene.rgb_top_first(scene)[1]
    errors.check("reading back the image")
    vtk_raycast.write_png(image_data, args.out_png)

    gl_renderer = vtk_raycast.Scene.gl_renderer(scene)
    result = {
        "peer": PEER_NAME + (" + vtkGPUVolumeRayCastMapper" if scene.part else ""),
        "vtk_version": vtkVersion.GetVTKVersion(),
        "frames": args.frames,
        "warmup": args.warmup,
        "frame_ms": [round(t, 3) for t in times],
        "median_ms": round(statistics.median(times), 3),
        "min_ms": round(min(times), 3),
        "mean_ms": round(statistics.fmean(times), 3),
        "renderer": gl_renderer,
        "lp_num_threads": os.environ.get("LP_NUM_THREADS"),
        "size": spec["size"],
        "meshes": len(spec["meshes"]),
        "triangles": scene.triangles,
        "volume": scene.part is not None,
        "depth_peeling": {"pass": pass_used, "used": used,
                          "max_peels": spec["depth_peeling"]["max_peels"],
                          "vtk_maximum_number_of_peels": scene.max_peels,
                          "occlusion_ratio": spec["depth_peeling"]["occlusion_ratio"],
                          "volumes": scene.part is not None},
        "rows": "top-first",
        "mapping": scene.part.mapping() if scene.part else None,
        "vtk_warnings": errors.warnings(),
    }
    vtk_raycast.write_result(result, args.out_json)
    return result


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--spec", required=True, help="benchmark spec JSON")
    p.add_argument("--out-json", required=True, help="timing result JSON to write")
    p.add_argument("--out-png", required=True, help="8-bit RGB PNG of the reference camera")
    p.add_argument("--frames", type=int, default=10, help="timed renders (default 10)")
    p.add_argument("--warmup", type=int, default=1, help="untimed renders first (default 1)")
    args = p.parse_args(argv)
    if args.frames < 1:
        p.error("--frames must be >= 1")
    if args.warmup < 1:
        p.error("--warmup must be >= 1 (the first render compiles shaders, uploads buffers)")
    return args


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        result = run(args)
    except InputError as e:
        print(f"vtk_depth_peeling: error: {e}", file=sys.stderr)
        return 2
    except RenderError as e:
        print(f"vtk_depth_peeling: error: {e}", file=sys.stderr)
        return 3
    print(f"{result['peer']}: median {result['median_ms']} ms, min {result['min_ms']} ms over "
          f"{result['frames']} frames, {result['triangles']} triangles, depth peeling "
          f"{result['depth_peeling']['pass']} on {result['renderer']} "
          f"(LP_NUM_THREADS={result['lp_num_threads']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
