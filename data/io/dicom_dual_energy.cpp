#include "data/io/dicom_dual_energy.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>

#include "data/channels.h"
#include "data/error.h"
#include "data/io/dicom_scan.h"

namespace easel {
namespace fs = std::filesystem;

namespace {

std::string kvText(double kvp) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g kV", kvp);
  return buf;
}

bool hasKvp(const DicomSeriesInfo& s) { return std::isfinite(s.kvp); }

std::string orNone(const std::string& uid) { return uid.empty() ? std::string("(none)") : uid; }

// "1.2.3 "desc" (8 slices): 80 kV, frame of reference 1.2.9, study 1.2.1": what decides
// whether a series can be one half of a pair.
std::string describe(const DicomSeriesInfo& s) {
  return dicom::describeSeries(s) + ": " + (hasKvp(s) ? kvText(s.kvp) : "no KVP") +
         ", frame of reference " + orNone(s.frameOfReferenceUid) + ", study " + orNone(s.studyUid);
}

std::string describeAll(const dicom::DirectoryScan& scan) {
  std::string out;
  for (const dicom::ScannedSeries& s : scan.series)
    out += (out.empty() ? "" : "; ") + describe(s.info);
  return out;
}

bool canPair(const DicomSeriesInfo& a, const DicomSeriesInfo& b) {
  return a.studyUid == b.studyUid && !a.frameOfReferenceUid.empty() &&
         a.frameOfReferenceUid == b.frameOfReferenceUid && a.sliceCount == b.sliceCount &&
         hasKvp(a) && hasKvp(b) && a.kvp != b.kvp;
}

std::vector<DualEnergyPair> pairsOf(const dicom::DirectoryScan& scan) {
  std::vector<DualEnergyPair> pairs;
  for (std::size_t i = 0; i < scan.series.size(); ++i)
    for (std::size_t j = i + 1; j < scan.series.size(); ++j) {
      const DicomSeriesInfo &a = scan.series[i].info, &b = scan.series[j].info;
      if (canPair(a, b))
        pairs.push_back(a.kvp < b.kvp ? DualEnergyPair{a, b} : DualEnergyPair{b, a});
    }
  const auto key = [](const DualEnergyPair& p) {
    return std::tie(p.low.studyUid, p.low.frameOfReferenceUid, p.low.kvp, p.high.kvp);
  };
  std::sort(pairs.begin(), pairs.end(),
            [&](const DualEnergyPair& x, const DualEnergyPair& y) { return key(x) < key(y); });
  return pairs;
}

const dicom::ScannedSeries* findSeries(const dicom::DirectoryScan& scan, const std::string& uid) {
  for (const dicom::ScannedSeries& s : scan.series)
    if (s.info.seriesUid == uid) return &s;
  return nullptr;
}

// The pair to load when no UIDs were given: the only one there is.
std::pair<const dicom::ScannedSeries*, const dicom::ScannedSeries*> onlyPair(
    const dicom::DirectoryScan& scan, const std::string& where) {
  const std::vector<DualEnergyPair> pairs = pairsOf(scan);
  if (pairs.empty())
    throw InputError(where,
                     "no dual-energy pair: no two series of one study share a "
                     "FrameOfReferenceUID and a slice count at two different KVPs; the "
                     "directory holds: " +
                         describeAll(scan));
  if (pairs.size() > 1) {
    std::string list;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      list += (i ? "; " : "") + std::to_string(i + 1) + ") low " + pairs[i].low.seriesUid + " (" +
              kvText(pairs[i].low.kvp) + ") + high " + pairs[i].high.seriesUid + " (" +
              kvText(pairs[i].high.kvp) + "), frame of reference " +
              pairs[i].low.frameOfReferenceUid;
    throw InputError(where, std::to_string(pairs.size()) + " dual-energy pairs: " + list +
                                "; choose one by giving its low and high SeriesInstanceUIDs");
  }
  return {findSeries(scan, pairs[0].low.seriesUid), findSeries(scan, pairs[0].high.seriesUid)};
}

const dicom::ScannedSeries& requestedSeries(const dicom::DirectoryScan& scan,
                                            const std::string& uid, const std::string& role,
                                            const std::string& where) {
  const dicom::ScannedSeries* s = findSeries(scan, uid);
  if (!s)
    throw InputError(where, "no series with SeriesInstanceUID " + uid + " (given as the " + role +
                                " kV series); the directory holds: " + describeAll(scan));
  return *s;
}

// The two series given by UID, checked to be two halves of one acquisition.
void checkRequestedPair(const DicomSeriesInfo& a, const DicomSeriesInfo& b,
                        const std::string& where) {
  const std::string both = "series " + a.seriesUid + " and " + b.seriesUid;
  if (a.seriesUid == b.seriesUid)
    throw InputError(where, "series " + a.seriesUid +
                                " is given as both the low and the high kV series of a "
                                "dual-energy pair");
  if (a.studyUid != b.studyUid)
    throw InputError(where, both + " are of different studies (StudyInstanceUID " +
                                orNone(a.studyUid) + " vs " + orNone(b.studyUid) +
                                "): not a dual-energy pair");
  if (a.frameOfReferenceUid != b.frameOfReferenceUid)
    throw InputError(where, both + " are in different frames of reference (FrameOfReferenceUID " +
                                orNone(a.frameOfReferenceUid) + " vs " +
                                orNone(b.frameOfReferenceUid) + "): not a dual-energy pair");
  if (hasKvp(a) && hasKvp(b) && a.kvp == b.kvp)
    throw InputError(
        where, both + " were both taken at " + kvText(a.kvp) + " (KVP): not a dual-energy pair");
}

}  // namespace

std::vector<DualEnergyPair> findDualEnergyPairs(const fs::path& dir) {
  return pairsOf(dicom::scanDicomDirectory(dir));
}

Volume loadDualEnergyStudy(const fs::path& dir, const std::string& lowSeriesUid,
                           const std::string& highSeriesUid) {
  const std::string where = dir.string();
  const dicom::DirectoryScan scan = dicom::scanDicomDirectory(dir);
  if (scan.series.empty()) throw InputError(where, "no DICOM image series, so no dual-energy pair");
  if (lowSeriesUid.empty() != highSeriesUid.empty())
    throw InputError(where,
                     "give both SeriesInstanceUIDs of the dual-energy pair (low and high "
                     "kV) or neither; got only the " +
                         std::string(lowSeriesUid.empty() ? "high" : "low") + " one, " +
                         (lowSeriesUid.empty() ? highSeriesUid : lowSeriesUid));

  std::vector<std::string> warnings;
  const dicom::ScannedSeries *low = nullptr, *high = nullptr;
  if (lowSeriesUid.empty()) {
    std::tie(low, high) = onlyPair(scan, where);
  } else {
    low = &requestedSeries(scan, lowSeriesUid, "low", where);
    high = &requestedSeries(scan, highSeriesUid, "high", where);
    checkRequestedPair(low->info, high->info, where);
    if (hasKvp(low->info) && hasKvp(high->info) && low->info.kvp > high->info.kvp) {
      warnings.push_back("series " + low->info.seriesUid + ", given as the low kV series, has " +
                         kvText(low->info.kvp) + " and " + high->info.seriesUid + " " +
                         kvText(high->info.kvp) + ": channels ordered by KVP, low kV first");
      std::swap(low, high);
    }
  }

  const bool named = hasKvp(low->info) && hasKvp(high->info);
  const std::string lowName = named ? kvText(low->info.kvp) : "low energy";
  const std::string highName = named ? kvText(high->info.kvp) : "high energy";
  if (!named) {
    std::string missing;
    for (const auto* s : {low, high})
      if (!hasKvp(s->info)) missing += (missing.empty() ? "" : " and ") + s->info.seriesUid;
    warnings.push_back("no KVP (0018,0060) in series " + missing +
                       ": channels named 'low energy' (" + low->info.seriesUid +
                       ") and 'high energy' (" + high->info.seriesUid + ") in the order given");
  }
  if (scan.series.size() > 2)
    warnings.push_back("the directory holds " + std::to_string(scan.series.size()) +
                       " series; loaded the dual-energy pair " + low->info.seriesUid + " + " +
                       high->info.seriesUid);

  std::vector<ChannelSource> sources;
  for (const auto& [s, name] : {std::pair{low, lowName}, std::pair{high, highName}})
    sources.push_back({dicom::loadScannedSeries(scan, *s, dir), name,
                       "series " + s->info.seriesUid + " (" + name + ")"});
  Volume v;
  try {
    v = assembleChannels(std::move(sources));
  } catch (const InputError& e) {
    // Both series live in `dir`: the error names them by UID and kV, and the directory here.
    throw InputError(where, e.what());
  }
  v.source = where + ": series " + low->info.seriesUid + " + " + high->info.seriesUid;
  warnings.insert(warnings.end(), v.warnings.begin(), v.warnings.end());
  v.warnings = std::move(warnings);
  return v;
}

}  // namespace easel
