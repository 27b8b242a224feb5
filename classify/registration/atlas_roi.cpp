#include "classify/registration/atlas_roi.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "classify/distance_transform.h"
#include "classify/fnv_hash.h"
#include "classify/lattice_filters.h"
#include "classify/registration/registration_grid.h"
#include "classify/registration/transform_file.h"
#include "classify/vessel_shift_cache.h"
#include "data/error.h"
#include "data/io/header_text.h"
#include "data/io/label_names.h"
#include "data/io/load_volume.h"
#include "data/suggest.h"

namespace easel {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxLabel = 65535;
// Past this many voxels the distances go on blocks of 2^n voxels: they change by at most a
// voxel's width per voxel, so a coarser lattice costs little accuracy and saves GPU memory.
constexpr std::size_t kMaxDistanceVoxels = std::size_t(8) << 20;

Volume loadAtlasFile(const std::string& file, const std::string& where, const char* what) {
  try {
    return loadVolume(file);
  } catch (const Error& e) {
    throw Error(where + ": the atlas " + what + " cannot be read: " + e.what());
  }
}

ScalarGrid labelGrid(const Volume& labels, const Volume& templ, const std::string& where) {
  if (labels.dims() != templ.dims())
    throw Error(where + ": the atlas labels " + labels.source + " are " +
                std::to_string(labels.dims()[0]) + "x" + std::to_string(labels.dims()[1]) + "x" +
                std::to_string(labels.dims()[2]) + ", the template " + templ.source + " " +
                std::to_string(templ.dims()[0]) + "x" + std::to_string(templ.dims()[1]) + "x" +
                std::to_string(templ.dims()[2]) + "; labels must be on the template's grid");
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::abs(labels.voxelToWorld[c][r] - templ.voxelToWorld[c][r]) > 1e-3)
        throw Error(where + ": the atlas labels " + labels.source +
                    " are not placed like the template " + templ.source +
                    " (their voxel-to-world matrices differ); labels must be on its grid");
  ScalarGrid g = physicalValues(labels);
  for (float x : g.v)
    if (!(x >= 0.0f && x <= float(kMaxLabel)) || x != std::floor(x))
      throw Error(where + ": the atlas labels " + labels.source + " hold the value " +
                  std::to_string(x) + "; labels are whole numbers in [0, 65535]");
  return g;
}

RegistrationOptions registrationOptions(const AtlasRoiSettings& s) {
  RegistrationOptions o;
  o.method = s.method;
  o.affine = s.affine;
  o.levels = s.levels;
  o.iterations = s.iterations;
  return o;
}

}  // namespace

std::vector<RegionSelector> resolveRegions(const AtlasRoiSettings& s,
                                           const std::vector<std::string>& names,
                                           const std::string& where) {
  std::vector<std::string> keys;
  for (const AtlasLabelFile& l : s.labels) keys.push_back(l.key);
  std::vector<RegionSelector> out;
  for (const std::string& region : s.regions) {
    RegionSelector sel;
    std::string rest = region;
    if (const std::size_t colon = region.find(':'); colon != std::string::npos) {
      const std::string key = region.substr(0, colon);
      const auto it = std::find(keys.begin(), keys.end(), key);
      if (it != keys.end()) {
        sel.file = int(it - keys.begin());
        rest = region.substr(colon + 1);
      }
    }
    if (const auto number = io::parseCount(rest)) {
      if (*number > std::uint64_t(kMaxLabel))
        throw Error(where + ": region '" + region + "': label numbers are at most 65535");
      sel.label = int(*number);
      out.push_back(sel);
      continue;
    }
    int found = -1;
    for (std::size_t i = 0; i < names.size() && found < 0; ++i)
      if (names[i] == rest) found = int(i);
    for (std::size_t i = 0; i < names.size() && found < 0; ++i)
      if (!names[i].empty() && io::lower(names[i]) == io::lower(rest)) found = int(i);
    if (found < 0) {
      if (names.empty())
        throw Error(where + ": region '" + region +
                    "' is a name, but the atlas gives no 'names' file; give label numbers or "
                    "a names file");
      std::string keyList;
      for (const std::string& k : keys) keyList += (keyList.empty() ? "" : ", ") + k + ":";
      throw Error(where + ": the atlas has no region named '" + rest + "'" +
                  suggestion(rest, names) + "; label files are qualified by " + keyList);
    }
    sel.label = found;
    out.push_back(sel);
  }
  return out;
}

std::vector<std::uint8_t> regionMask(const std::vector<ScalarGrid>& labels,
                                     const std::vector<RegionSelector>& regions) {
  if (labels.empty()) return {};
  std::vector<std::uint8_t> mask(labels[0].count(), 0);
  for (const RegionSelector& r : regions)
    for (std::size_t f = 0; f < labels.size(); ++f) {
      if (r.file >= 0 && std::size_t(r.file) != f) continue;
      const std::vector<float>& v = labels[f].v;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i] == float(r.label)) mask[i] = 1;
    }
  return mask;
}

fs::path registrationCacheFile(const Volume& volume, const Volume& moving,
                               const AtlasRoiSettings& s) {
  Fnv f;
  f.text("atlas-registration v1");
  hashVolume(f, volume);
  hashVolume(f, moving);
  f.value(s.method);
  f.value(s.affine);
  f.value(s.levels);
  f.value(s.iterations);
  char name[64];
  std::snprintf(name, sizeof name, "registration-%016llx.nii.gz",
                static_cast<unsigned long long>(f.result()));
  return cacheDirectory() / name;
}

AtlasRoi computeAtlasRoi(const Volume& volume, const AtlasRoiSettings& s, const std::string& where,
                         const Progress& progress, AtlasRoiReport* report) {
  const auto start = std::chrono::steady_clock::now();
  AtlasRoiReport local;
  AtlasRoiReport& rep = report ? *report : local;
  rep = AtlasRoiReport();
  s.validate(where);
  const Volume templ = loadAtlasFile(s.templateFile, where, "template");
  std::vector<ScalarGrid> labels;
  for (const AtlasLabelFile& l : s.labels)
    labels.push_back(labelGrid(loadAtlasFile(l.file, where, "labels"), templ, where));
  std::vector<std::string> names;
  if (!s.names.empty()) {
    try {
      names = loadLabelNames(s.names);
    } catch (const Error& e) {
      throw Error(where + ": the atlas names cannot be read: " + e.what());
    }
  }
  // Before the registration: a typo in a region name should not cost a minute.
  const std::vector<RegionSelector> regions = resolveRegions(s, names, where);

  AtlasRoi roi;
  const Progress registering{
      [&](double fraction, const std::string& stage) { progress(0.9 * fraction, stage); },
      progress.cancel};
  if (!s.transform.empty()) {
    roi.transform = loadTransformField(s.transform);
    rep.transformSource = s.transform;
  } else {
    fs::path cache;
    if (s.cache) {
      cache = registrationCacheFile(volume, templ, s);
      std::error_code ec;
      if (!fs::exists(cache, ec)) {
        rep.cacheMiss = "missing";
      } else {
        try {
          roi.transform = loadTransformField(cache);
          rep.cacheHit = true;
          rep.transformSource = cache.string();
        } catch (const Error& e) {
          rep.cacheMiss = std::string("unreadable (") + e.what() + ")";
        }
      }
    }
    if (!rep.cacheHit) {
      ScalarGrid fixed;
      try {
        fixed = physicalValues(volume);
      } catch (const Error& e) {
        throw Error(where + ": the atlas is registered to one channel: " + e.what());
      }
      roi.transform = registerImages(fixed, physicalValues(templ), registrationOptions(s),
                                     registering, &rep.registration);
      rep.transformSource = "registered";
      if (s.cache) {
        try {
          std::error_code ec;
          fs::create_directories(cache.parent_path(), ec);
          writeTransformField(roi.transform, volume.dims(), volume.voxelToWorld, cache);
          rep.transformSource = cache.string();
        } catch (const Error& e) {
          rep.cacheWriteError = e.what();
        }
      }
    }
  }
  progress.checkCancel();
  progress(0.9, "carrying the atlas labels over");

  int f = 1;
  while (volume.voxelCount() / (std::size_t(f) * f * f) > kMaxDistanceVoxels) f *= 2;
  const ScalarGrid lattice = f == 1 ? makeGrid(volume.dims(), volume.voxelToWorld)
                                    : coarseLattice(volume.dims(), volume.voxelToWorld, f);
  std::vector<ScalarGrid> warped;
  for (const ScalarGrid& l : labels)
    warped.push_back(resampleLabels(l, roi.transform, lattice.dims, lattice.voxelToWorld));
  const std::vector<std::uint8_t> mask = regionMask(warped, regions);
  rep.regionVoxels = std::size_t(std::count(mask.begin(), mask.end(), std::uint8_t(1)));
  if (rep.regionVoxels == 0) {
    std::string list;
    for (const std::string& r : s.regions) list += (list.empty() ? "'" : ", '") + r + "'";
    throw Error(where + ": the regions " + list +
                " cover no voxel of the volume once the atlas is registered to it");
  }
  progress(0.95, "distances to the regions");
  ScalarGrid distance = signedDistance(mask, lattice);
  // A region covering the whole volume has no outside: -infinity inside would turn into NaN
  // under the GPU's interpolation weights.
  for (float& d : distance.v) d = std::max(d, -1e6f);
  rep.distanceDims = distance.dims;
  roi.distance = std::make_shared<const ScalarGrid>(std::move(distance));
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress(1.0, "regions of interest");
  return roi;
}

}  // namespace easel
