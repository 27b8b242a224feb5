#include "tests/bench/peer_vtk.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "data/error.h"
#include "data/io/load_volume.h"
#include "tests/support/data_root.h"

namespace easel::bench {

namespace {

// One entry of the spec's volume: the voxels at `raw`, their frame and rescale.
nlohmann::json volumeSpec(const Volume& v, const std::string& raw) {
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.push_back(v.voxelToWorld[c][r]);  // row-major
  const auto& d = v.dims();
  return {{"raw", raw},
          {"dims", {d[0], d[1], d[2]}},
          {"type", voxelTypeName(v.type())},
          {"voxel_to_world", m},
          {"rescale", {v.rescaleSlope, v.rescaleIntercept}}};
}

nlohmann::json transferFunctionSpec(const RenderJob& job) {
  nlohmann::json points = nlohmann::json::array();
  // The peer gets the table Easel samples, entry by entry, so both interpolate the same
  // piecewise-linear function (widgets have no VTK equivalent).
  const TfLut& lut = job.lut;
  const std::size_t n = lut.rgba.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4& e = lut.rgba[i];
    points.push_back({lut.lo + (lut.hi - lut.lo) * double(i) / double(n - 1), e.r, e.g, e.b, e.a});
  }
  return {{"points", points}, {"opacity_unit_distance", job.opacityUnitDistance}};
}

// The keys all volumes of a frame share: camera, size, step, shading, background, kernel.
nlohmann::json viewSpec(const RenderJob& job) {
  const ShadingParams& sp = job.shadingParams;
  return {{"camera", peerCameraSpec(job.camera)},
          {"size", {job.settings.width, job.settings.height}},
          {"sample_distance_mm", job.worldStep()},
          {"shading", job.settings.shading},
          {"shading_material",
           {{"ambient", sp.ambient},
            {"diffuse", sp.diffuse},
            {"specular", sp.specular},
            {"specular_power", sp.shininess}}},
          {"background",
           {job.settings.background.r, job.settings.background.g, job.settings.background.b}},
          {"interpolation", job.settings.kernel == Kernel::Nearest ? "nearest" : "linear"}};
}

nlohmann::json specFor(const RenderJob& job, const std::string& raw) {
  nlohmann::json spec = viewSpec(job);
  addPeerVolumeSpec(spec, job, raw);
  return spec;
}

}  // namespace

nlohmann::json peerViewSpec(const RenderJob& job) { return viewSpec(job); }

nlohmann::json peerCameraSpec(const Camera& cam) {
  return {{"eye", {cam.eye.x, cam.eye.y, cam.eye.z}},
          {"target", {cam.target.x, cam.target.y, cam.target.z}},
          {"up", {cam.up.x, cam.up.y, cam.up.z}},
          {"fov_y_degrees", cam.fovYDegrees}};
}

void addPeerVolumeSpec(nlohmann::json& spec, const RenderJob& job, const std::string& raw) {
  spec["volume"] = volumeSpec(*job.volume, raw);
  spec["transfer_function"] = transferFunctionSpec(job);
}

void writeRawVoxels(const Volume& v, const std::filesystem::path& path) {
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.byteSize()));
  if (!f) throw Error("cannot write the peer's voxels to " + path.string());
}

PeerResult runPeerScript(const std::string& script, const std::filesystem::path& workDir,
                         const std::string& name, const std::vector<std::filesystem::path>& raws,
                         int frames, int warmup) {
  PeerResult r;
  const std::filesystem::path spec = workDir / (name + ".spec.json");
  const std::filesystem::path out = workDir / (name + ".vtk.json");
  const std::filesystem::path png = workDir / (name + ".vtk.png");
  const std::filesystem::path log = workDir / (name + ".vtk.log");
  std::ostringstream cmd;
  cmd << "xvfb-run -a /usr/bin/python3 '" << (test::sourceRoot() / "tests/peers" / script).string()
      << "'"
      << " --spec '" << spec.string() << "' --out-json '" << out.string() << "' --out-png '"
      << png.string() << "' --frames " << frames << " --warmup " << warmup << " > '" << log.string()
      << "' 2>&1";
  const int rc = std::system(cmd.str().c_str());
  for (const auto& raw : raws) std::filesystem::remove(raw);
  if (rc != 0) {
    std::ifstream l(log);
    std::stringstream s;
    s << l.rdbuf();
    r.error = "VTK peer failed (exit " + std::to_string(rc) + "): " + s.str();
    return r;
  }
  std::ifstream f(out);
  const nlohmann::json j = nlohmann::json::parse(f);
  r.medianMs = j.at("median_ms").get<double>();
  r.minMs = j.at("min_ms").get<double>();
  r.renderer = j.value("renderer", "");
  r.image = readImage(png);
  r.result = j;
  r.ran = true;
  return r;
}

namespace {

// Why job k cannot share the peer's frame with job 0, or "" when it can.
std::string frameMismatch(const RenderJob& first, const RenderJob& job, std::size_t k) {
  const std::string which = "job " + std::to_string(k) + " ";
  const Camera& a = first.camera;
  const Camera& b = job.camera;
  if (a.eye != b.eye || a.target != b.target || a.up != b.up || a.fovYDegrees != b.fovYDegrees ||
      a.orthographic != b.orthographic)
    return which + "has a different camera from job 0";
  const RenderSettings& s = first.settings;
  const RenderSettings& t = job.settings;
  if (s.width != t.width || s.height != t.height)
    return which + "has a different image size from job 0";
  if (s.background != t.background) return which + "has a different background from job 0";
  if (s.kernel != t.kernel) return which + "has a different kernel from job 0";
  if (s.shading != t.shading) return which + "has a different shading setting from job 0";
  // The peer has one sample distance for all volumes (VTK marches the multi-volume's bounding
  // box on one lattice), so the world steps must agree, not the relative steps.
  if (std::abs(first.worldStep() - job.worldStep()) > 1e-9 * first.worldStep())
    return which + "has world step " + std::to_string(job.worldStep()) + " mm, job 0 has " +
           std::to_string(first.worldStep()) + " mm";
  return "";
}

}  // namespace

PeerResult runVtkPeer(const RenderJob& job, const std::filesystem::path& workDir,
                      const std::string& name, int frames, int warmup) {
  PeerResult r;
  if (job.camera.orthographic) {
    r.error = "the VTK peer spec has no orthographic camera";
    return r;
  }
  std::filesystem::create_directories(workDir);
  const std::filesystem::path raw = workDir / (name + ".raw");
  writeRawVoxels(*job.volume, raw);
  // Absolute: the peer resolves relative raw paths against the spec's folder.
  std::ofstream(workDir / (name + ".spec.json"))
      << specFor(job, std::filesystem::absolute(raw).string()).dump(1);
  return runPeerScript("vtk_raycast.py", workDir, name, {raw}, frames, warmup);
}

PeerResult runVtkMultiPeer(const std::vector<const RenderJob*>& jobs,
                           const std::filesystem::path& workDir, const std::string& name,
                           int frames, int warmup) {
  PeerResult r;
  if (jobs.size() < 2) {
    r.error = "the VTK multi-volume peer needs at least 2 jobs, got " +
              std::to_string(jobs.size()) + " (use runVtkPeer for one)";
    return r;
  }
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    if (!jobs[k] || !jobs[k]->volume) {
      r.error = "job " + std::to_string(k) + " has no volume";
      return r;
    }
    r.error = frameMismatch(*jobs[0], *jobs[k], k);
    if (!r.error.empty()) return r;
  }
  const RenderJob& view = *jobs[0];
  if (view.camera.orthographic) {
    r.error = "the VTK peer spec has no orthographic camera";
    return r;
  }
  if (view.settings.shading) {
    // vtk_raycast.py refuses it too; saying so here avoids writing the volumes for nothing.
    r.error =
        "the VTK multi-volume peer renders unshaded only: VTK 9.1's multi-volume lighting "
        "mixes coordinate frames (tests/peers/README.md, \"Multi-volume specs\")";
    return r;
  }
  std::filesystem::create_directories(workDir);
  nlohmann::json spec = viewSpec(view);
  nlohmann::json volumes = nlohmann::json::array();
  std::vector<std::filesystem::path> raws;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const std::filesystem::path raw = workDir / (name + ".vol" + std::to_string(k) + ".raw");
    writeRawVoxels(*jobs[k]->volume, raw);
    raws.push_back(raw);
    nlohmann::json entry = volumeSpec(*jobs[k]->volume, std::filesystem::absolute(raw).string());
    entry["transfer_function"] = transferFunctionSpec(*jobs[k]);
    volumes.push_back(std::move(entry));
  }
  spec["volumes"] = std::move(volumes);
  std::ofstream(workDir / (name + ".spec.json")) << spec.dump(1);
  return runPeerScript("vtk_raycast.py", workDir, name, raws, frames, warmup);
}

}  // namespace easel::bench
