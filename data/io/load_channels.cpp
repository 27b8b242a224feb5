#include "data/io/load_channels.h"

#include "data/channels.h"
#include "data/error.h"
#include "data/io/load_volume.h"

namespace easel {

Volume loadChannels(const std::vector<ChannelFile>& files) {
  // Checked here too, so that five large files are not read only to be refused.
  if (files.empty() || files.size() > 4) {
    std::string names;
    for (const ChannelFile& f : files) names += (names.empty() ? "" : ", ") + f.path.string();
    throw Error("a multi-channel volume is made of 1 to 4 files, got " +
                std::to_string(files.size()) + (names.empty() ? "" : ": " + names));
  }
  std::vector<ChannelSource> sources;
  for (const ChannelFile& f : files) {
    LoadOptions options;
    options.seriesUid = f.seriesUid;
    sources.push_back({loadVolume(f.path, options), f.name, f.path.string()});
  }
  return assembleChannels(std::move(sources));
}

}  // namespace easel
