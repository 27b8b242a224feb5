#pragma once
// Tuned shift fields cached on disk: tuning a CTA takes seconds to minutes, opening it again
// should not. A cache file is keyed by everything the field depends on (the voxels, their
// geometry and rescale, the vessel widget, the tuning) and carries a checksum of its payload; a
// file whose key or checksum does not match, or that cannot be read, is recomputed and
// replaced, never trusted. Files are written to a temporary name and renamed.
//
// Folder: EASEL_CACHE_DIR, else $XDG_CACHE_HOME/easel, else $HOME/.cache/easel.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "classify/vessel_shift.h"

namespace easel {

std::filesystem::path cacheDirectory();

// 64-bit FNV-1a over the inputs of tuneVesselShifts.
std::uint64_t vesselShiftKey(const Volume& volume, const Widget& vesselWidget,
                             const VesselTuning& tuning);

// The field stored under `key` in `file`, or nullopt with `why` saying what did not match
// ("missing", "key mismatch", "checksum mismatch", "truncated", ...).
std::optional<ScalarGrid> readShiftCache(const std::filesystem::path& file, std::uint64_t key,
                                         std::string* why);
// Stores `field` under `key`; throws InputError naming the file when it cannot be written.
void writeShiftCache(const std::filesystem::path& file, std::uint64_t key, const ScalarGrid& field);

// What cachedVesselShifts did, for --explain and the viewer.
struct ShiftCacheReport {
  std::filesystem::path file;
  bool hit = false;
  std::string miss;        // why it was recomputed ("" on a hit)
  std::string writeError;  // the cache could not be written ("" if it was, or on a hit)
};

// The tuned field from the cache in cacheDirectory() when it matches, else tuned now and
// stored there (a cache that cannot be written is reported, not fatal).
ScalarGrid cachedVesselShifts(const Volume& volume, const Widget& vesselWidget,
                              const VesselTuning& tuning, const std::string& where,
                              const Progress& progress, ShiftCacheReport* report,
                              VesselShiftStats* stats = nullptr);

}  // namespace easel
