#pragma once
// From a scene's "atlas" (data/scene/atlas_settings.h) to the distances that de-emphasise
// everything outside the chosen regions (docs/atlas-roi.md): the atlas template registered to
// the volume (or a transform file, or the disk cache), its label volumes carried over by
// nearest-label sampling, the chosen regions' union, and its signed distance in mm.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "classify/progress.h"
#include "classify/registration/displacement_field.h"
#include "classify/registration/registration.h"
#include "classify/scalar_grid.h"
#include "data/scene/atlas_settings.h"
#include "data/volume.h"

namespace easel {

// One chosen region: label `label` of label file `file` (-1: of every label file).
struct RegionSelector {
  int file = -1;
  int label = 0;
};

// The regions of `settings` by number or name ("key:" picks a label file). easel::Error
// naming `where` for an unknown key, name (with the closest names) or a number out of 0..65535.
std::vector<RegionSelector> resolveRegions(const AtlasRoiSettings& settings,
                                           const std::vector<std::string>& names,
                                           const std::string& where);

// Voxels (x fastest) of the warped label volumes that any selector claims.
std::vector<std::uint8_t> regionMask(const std::vector<ScalarGrid>& labels,
                                     const std::vector<RegionSelector>& regions);

// What computeAtlasRoi did, for --explain, the viewer and the figures.
struct AtlasRoiReport {
  std::string transformSource;  // "registered", the transform file, or the cache file
  bool cacheHit = false;
  std::string cacheMiss;        // why the cache was not used ("" on a hit or without cache)
  std::string cacheWriteError;  // the cache could not be written
  RegistrationReport registration;
  std::size_t regionVoxels = 0;  // on the distance lattice
  std::array<int, 3> distanceDims{0, 0, 0};
  double seconds = 0.0;
};

struct AtlasRoi {
  SpatialTransform transform;                  // the volume's world -> the atlas's world
  std::shared_ptr<const ScalarGrid> distance;  // signed mm, finite, on the volume's lattice
                                               // (blocks of 2^n voxels past 8M voxels)
};

// easel::Error naming `where` (the scene entry) and the file for unreadable atlas files, label
// volumes off the template's grid, unknown regions, and regions that cover no voxel of the
// volume once registered; Cancelled when progress asks.
AtlasRoi computeAtlasRoi(const Volume& volume, const AtlasRoiSettings& settings,
                         const std::string& where, const Progress& progress,
                         AtlasRoiReport* report = nullptr);

// The cache file of a registration of `moving` (the template) to `volume` with these settings
// (keyed by both images' voxels and geometry and the registration options), under
// cacheDirectory() (classify/vessel_shift_cache.h).
std::filesystem::path registrationCacheFile(const Volume& volume, const Volume& moving,
                                            const AtlasRoiSettings& settings);

}  // namespace easel
