#include "tests/bench/peer_vtk.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "data/io/load_volume.h"
#include "tests/support/data_root.h"


namespace easel::bench {

namespace {

nlohmann::json specFor(const RenderJob& job, const std::string& raw) {
  const Volume& v = *job.volume;
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.push_back(v.voxelToWorld[c][r]);  // row-major
  nlohmann::json points = nlohmann::json::array();
  // The peer gets the table Easel samples, entry by entry, so both interpolate the same
  // piecewise-linear function (widgets have no VTK equivalent).
  const TfLut& lut = job.lut;
  const std::size_t n = lut.rgba.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec4& e = lut.rgba[i];
    points.push_back({lut.lo + (lut.hi - lut.lo) * double(i) / double(n - 1), e.r, e.g, e.b, e.a});
  }
  const auto& d = v.dims();
  const Camera& cam = job.camera;
  const ShadingParams& sp = job.shadingParams;
  return {
      {"volume",
       {{"raw", raw},
        {"dims", {d[0], d[1], d[2]}},
        {"type", voxelTypeName(v.type())},
        {"voxel_to_world", m},
        {"rescale", {v.rescaleSlope, v.rescaleIntercept}}}},
      {"transfer_function",
       {{"points", points}, {"opacity_unit_distance", job.opacityUnitDistance}}},
      {"camera",
       {{"eye", {cam.eye.x, cam.eye.y, cam.eye.z}},
        {"target", {cam.target.x, cam.target.y, cam.target.z}},
        {"up", {cam.up.x, cam.up.y, cam.up.z}},
        {"fov_y_degrees", cam.fovYDegrees}}},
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

}  // namespace

PeerResult runVtkPeer(const RenderJob& job,
                      const std::filesystem::path& workDir, const std::string& name, int frames,
                      int warmup) {
  PeerResult r;
  if (job.camera.orthographic) {
    r.error = "the VTK peer spec has no orthographic camera";
    return r;
  }
  std::filesystem::create_directories(workDir);
  const std::filesystem::path raw = workDir / (name + ".raw");
  const std::filesystem::path spec = workDir / (name + ".spec.json");
  const std::filesystem::path out = workDir / (name + ".vtk.json");
  const std::filesystem::path png = workDir / (name + ".vtk.png");
  const std::filesystem::path log = workDir / (name + ".vtk.log");
  {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(job.volume->data()),
            std::streamsize(job.volume->byteSize()));
    std::ofstream(spec) << specFor(job, raw.string()).dump(1);
  }
  std::ostringstream cmd;
  cmd << "xvfb-run -a /usr/bin/python3 '"
      << (test::sourceRoot() / "tests/peers/vtk_raycast.py").string() << "'"
      << " --spec '" << spec.string() << "' --out-json '" << out.string() << "' --out-png '"
      << png.string() << "' --frames " << frames << " --warmup " << warmup << " > '"
      << log.string() << "' 2>&1";
  const int rc = std::system(cmd.str().c_str());
  std::filesystem::remove(raw);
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
  r.ran = true;
  return r;
}

}  // namespace easel::bench
