#include "data/channels.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>

#include "data/error.h"

namespace easel {
namespace {

constexpr int kMaxChannels = 4;
constexpr double kPositionTolerance = 1e-4;  // mm: spacing and origin
constexpr double kCosineTolerance = 1e-6;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string triple(glm::dvec3 v) {
  return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}

std::string dimsText(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "T1" for "/d/T1.nii.gz": the file name less the extension of a volume format, so that the
// name a user sees is the one they gave the file. A directory (a DICOM series) keeps its name.
std::string stemOf(const std::string& path) {
  std::filesystem::path p = std::filesystem::path(path).lexically_normal();
  std::string leaf = p.filename().string();
  if (leaf.empty()) leaf = p.parent_path().filename().string();  // "/d/series/"
  static const char* const kExtensions[] = {".nii.gz", ".nii", ".nrrd", ".nhdr", ".mha",
                                            ".mhd",    ".vti", ".vtk",  ".dcm"};
  const std::string low = lower(leaf);
  for (const char* ext : kExtensions) {
    const std::size_t n = std::strlen(ext);
    if (low.size() > n && low.ends_with(ext)) return leaf.substr(0, leaf.size() - n);
  }
  return leaf;
}

// Direction cosines: the voxel-to-world columns divided by their lengths (shear included).
glm::dmat3 directionOf(const Volume& v) {
  const glm::dvec3 s = v.spacing();
  glm::dmat3 d(1.0);
  for (int a = 0; a < 3; ++a) d[a] = glm::dvec3(v.voxelToWorld[a]) / s[a];
  return d;
}

std::string directionText(const glm::dmat3& d) {
  return "(" + triple(d[0]) + ", " + triple(d[1]) + ", " + triple(d[2]) + ")";
}

// Every way in which `b` is off the grid of `a`, "; "-separated, b's value first; empty when
// they share one grid.
std::string gridDifferences(const Volume& b, const Volume& a) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  if (b.dims() != a.dims()) add("dims " + dimsText(b.dims()) + " vs " + dimsText(a.dims()));
  const glm::dvec3 sa = a.spacing(), sb = b.spacing();
  bool spacingDiffers = false;
  for (int i = 0; i < 3; ++i)
    spacingDiffers = spacingDiffers || !(std::abs(sa[i] - sb[i]) <= kPositionTolerance);
  if (spacingDiffers) add("spacing " + triple(sb) + " vs " + triple(sa) + " mm");
  const glm::dvec3 oa(a.voxelToWorld[3]), ob(b.voxelToWorld[3]);
  if (!(glm::length(oa - ob) <= kPositionTolerance))
    add("origin " + triple(ob) + " vs " + triple(oa) + " mm");
  const glm::dmat3 da = directionOf(a), db = directionOf(b);
  bool directionDiffers = false;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      directionDiffers = directionDiffers || !(std::abs(da[c][r] - db[c][r]) <= kCosineTolerance);
  if (directionDiffers) add("direction " + directionText(db) + " vs " + directionText(da));
  return out;
}

// Copies channel `from` of `src` into channel `to` of `dst` (same voxel count). Values pass
// through double, which holds every uint8/int16/uint16/float32 value exactly; the destination
// is the sources' common type or float32, so nothing is rounded.
template <class Dst, class Src>
void copyTyped(const Src* s, int sStride, int from, Dst* d, int dStride, int to, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    d[i * std::size_t(dStride) + std::size_t(to)] =
        static_cast<Dst>(s[i * std::size_t(sStride) + std::size_t(from)]);
}

template <class Dst>
void copyFrom(const Volume& src, int from, Dst* d, int dStride, int to) {
  const std::size_t n = src.voxelCount();
  const int sStride = src.components();
  switch (src.type()) {
    case VoxelType::U8:
      copyTyped(src.as<std::uint8_t>(), sStride, from, d, dStride, to, n);
      break;
    case VoxelType::I16:
      copyTyped(src.as<std::int16_t>(), sStride, from, d, dStride, to, n);
      break;
    case VoxelType::U16:
      copyTyped(src.as<std::uint16_t>(), sStride, from, d, dStride, to, n);
      break;
    case VoxelType::F32:
      copyTyped(src.as<float>(), sStride, from, d, dStride, to, n);
      break;
  }
}

void copyChannel(const Volume& src, int from, Volume& dst, int to) {
  const int stride = dst.components();
  switch (dst.type()) {
    case VoxelType::U8:
      copyFrom(src, from, dst.as<std::uint8_t>(), stride, to);
      break;
    case VoxelType::I16:
      copyFrom(src, from, dst.as<std::int16_t>(), stride, to);
      break;
    case VoxelType::U16:
      copyFrom(src, from, dst.as<std::uint16_t>(), stride, to);
      break;
    case VoxelType::F32:
      copyFrom(src, from, dst.as<float>(), stride, to);
      break;
  }
  dst.invalidateStatistics();
}

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

std::string nameList(const Volume& v) {
  std::string out;
  for (int c = 0; c < v.components(); ++c)
    out += (c ? ", " : "") + std::to_string(c) + " " + inQuotes(v.channelName(c));
  return out;
}

}  // namespace

Volume assembleChannels(std::vector<ChannelSource> sources) {
  if (sources.empty() || sources.size() > std::size_t(kMaxChannels))
    throw Error("a multi-channel volume has 1 to " + std::to_string(kMaxChannels) +
                " channels, got " + std::to_string(sources.size()) + " sources");
  // Where each source came from, for messages: its path, else what the volume says.
  std::vector<std::string> where(sources.size());
  for (std::size_t c = 0; c < sources.size(); ++c) {
    ChannelSource& s = sources[c];
    where[c] = !s.path.empty()            ? s.path
               : !s.volume.source.empty() ? s.volume.source
                                          : "channel " + std::to_string(c);
    if (s.volume.voxelCount() == 0) throw InputError(where[c], "the volume is empty");
    if (s.volume.components() != 1)
      throw InputError(where[c], "has " + std::to_string(s.volume.components()) +
                                     " components per voxel; each channel source must be "
                                     "a single-channel volume");
    if (s.name.empty()) s.name = stemOf(where[c]);
    if (s.name.empty()) s.name = "channel " + std::to_string(c);
    for (std::size_t e = 0; e < c; ++e)
      if (sources[e].name == s.name)
        throw InputError(where[c], "channel name " + inQuotes(s.name) + " is also the name of " +
                                       inQuotes(where[e]) + "; channel names must be unique");
  }
  const Volume& first = sources.front().volume;
  for (std::size_t c = 1; c < sources.size(); ++c) {
    const std::string diff = gridDifferences(sources[c].volume, first);
    if (!diff.empty())
      throw InputError(where[c], "not on the grid of " + inQuotes(where[0]) + ": " + diff);
  }

  VoxelType type = first.type();
  for (const ChannelSource& s : sources)
    if (s.volume.type() != type) type = VoxelType::F32;
  Volume out(first.dims(), type, int(sources.size()));
  out.voxelToWorld = first.voxelToWorld;
  out.frameNote = first.frameNote;
  for (std::size_t c = 0; c < sources.size(); ++c) {
    const ChannelSource& s = sources[c];
    copyChannel(s.volume, 0, out, int(c));
    out.channels.push_back({s.name, s.volume.slopeOf(0), s.volume.interceptOf(0)});
    out.source += (c ? " + " : "") + where[c];
    for (const std::string& w : s.volume.warnings) out.warnings.push_back(s.name + ": " + w);
  }
  out.rescaleSlope = out.channels[0].slope;
  out.rescaleIntercept = out.channels[0].intercept;
  return out;
}

Volume selectChannels(const Volume& v, const std::vector<int>& which) {
  const std::string name = v.source.empty() ? std::string("the volume") : inQuotes(v.source);
  if (which.empty() || which.size() > std::size_t(kMaxChannels))
    throw Error("select 1 to " + std::to_string(kMaxChannels) + " channels of " + name + ", not " +
                std::to_string(which.size()));
  for (int c : which)
    if (c < 0 || c >= v.components())
      throw Error("channel " + std::to_string(c) + " does not exist in " + name + ", which has " +
                  std::to_string(v.components()) + " (" + nameList(v) + ")");

  Volume out(v.dims(), v.type(), int(which.size()));
  out.voxelToWorld = v.voxelToWorld;
  out.source = v.source;
  out.warnings = v.warnings;
  out.frameNote = v.frameNote;
  for (std::size_t c = 0; c < which.size(); ++c) copyChannel(v, which[c], out, int(c));
  out.rescaleSlope = v.slopeOf(which[0]);
  out.rescaleIntercept = v.interceptOf(which[0]);
  // A scalar result has no channel list (as every scalar volume); unnamed channels stay unnamed
  // only while they share one rescale, which they do when the input had no list either.
  if (which.size() > 1 && !v.channels.empty()) {
    for (std::size_t c = 0; c < which.size(); ++c) {
      Volume::Channel ch = v.channels[std::size_t(which[c])];
      // A repeated channel (one channel on both axes of a 2D function) needs its own name.
      int copies = 1;
      for (std::size_t e = 0; e < c; ++e) copies += which[e] == which[c] ? 1 : 0;
      if (copies > 1) ch.name += " (" + std::to_string(copies) + ")";
      out.channels.push_back(ch);
    }
  }
  return out;
}

int channelIndex(const Volume& v, const std::string& nameOrIndex, const std::string& where) {
  for (int c = 0; c < v.components(); ++c)
    if (v.channelName(c) == nameOrIndex) return c;
  std::vector<int> folded;
  for (int c = 0; c < v.components(); ++c)
    if (lower(v.channelName(c)) == lower(nameOrIndex)) folded.push_back(c);
  if (folded.size() == 1) return folded[0];
  if (folded.size() > 1)
    throw InputError(where, "channel " + inQuotes(nameOrIndex) +
                                " matches several channels when case is ignored; give its exact "
                                "name or index: " +
                                nameList(v));
  const bool decimal = !nameOrIndex.empty() && nameOrIndex.size() <= 9 &&
                       std::all_of(nameOrIndex.begin(), nameOrIndex.end(), [](char ch) {
                         return std::isdigit(static_cast<unsigned char>(ch));
                       });
  if (decimal && std::stoi(nameOrIndex) < v.components()) return std::stoi(nameOrIndex);
  throw InputError(where, "no channel " + inQuotes(nameOrIndex) + "; the volume has " +
                              std::to_string(v.components()) +
                              (v.components() == 1 ? " channel: " : " channels: ") + nameList(v));
}

}  // namespace easel
