#include "classify/nmd_cache.h"

#include <sstream>

#include "classify/nmd_encoder.h"
#include "tf/classifiers.h"

namespace easel {

namespace {

// What a float volume's classifier responses depend on: the enabled labelled widgets' shapes.
std::string widgetShapes(const TransferFunction& tf) {
  std::ostringstream s;
  s.precision(17);
  for (const Widget& w : tf.widgets()) {
    if (!w.enabled || w.label.empty()) continue;
    s << w.label << '|' << int(w.shape) << '|' << int(w.axes) << '|' << int(w.role);
    for (double p : w.p) s << ',' << p;
    for (const auto& q : w.opacityPoints) s << ';' << q.value << ':' << q.opacity;
    s << '\n';
  }
  return s.str();
}

NmdVolume assemble(const NmdGrid& grid, const std::vector<std::string>& materials,
                   const std::vector<const std::vector<std::uint8_t>*>& channels) {
  NmdVolume v;
  v.grid = grid;
  v.materials = materials;
  v.texelChannels = NmdVolume::texelChannelsFor(int(materials.size()));
  const std::size_t blocks = grid.blockCount(), tc = std::size_t(v.texelChannels);
  v.texels.assign(blocks * tc, 0);
  for (std::size_t c = 0; c < channels.size(); ++c)
    for (std::size_t b = 0; b < blocks; ++b) v.texels[b * tc + c] = (*channels[c])[b];
  return v;
}

}  // namespace

std::shared_ptr<const NmdVolume> NmdCache::update(const Volume& volume, const TransferFunction& tf,
                                                  int threads) {
  const auto start = std::chrono::steady_clock::now();
  stats_ = {};
  if (tf.conditions.empty()) return nullptr;
  const VolumeIdentity id{
      &volume,      volume.data(), volume.revision(), volume.rescaleSlope, volume.rescaleIntercept,
      volume.source};
  const NmdGrid grid = NmdGrid::forVolume(volume.dims(), tf.conditions.nmd);
  if (!(id == identity_) || !(grid == grid_)) {
    channels_.clear();
    identity_ = id;
    grid_ = grid;
  }
  const MaterialClassifiers classifiers(tf);
  // Exact comparison through the per-stored-value table where there is one.
  const bool integer = volume.type() != VoxelType::F32 && !classifiers.usesGradient();
  const std::string shapes = integer ? std::string() : widgetShapes(tf);
  const std::vector<std::string> materials = tf.conditions.materials();
  std::vector<const std::vector<std::uint8_t>*> ordered;
  bool changed = !last_ || last_->materials != materials || !(last_->grid == grid);
  for (const std::string& m : materials) {
    Channel& ch = channels_[m];
    std::vector<float> signature;
    bool fresh = !ch.values.empty();
    if (integer) {
      signature = storedValueProbabilities(volume, classifiers, m);
      fresh = fresh && signature == ch.signature;
    } else {
      fresh = fresh && shapes == ch.widgetSignature;
    }
    if (!fresh) {
      // For integer volumes the signature is the per-stored-value table: looked up, not rebuilt.
      ch.values =
          quantiseNmd(blockAverages(integer ? probabilitiesFromStoredValues(volume, signature)
                                            : materialProbabilities(volume, classifiers, m),
                                    grid, threads));
      ch.signature = std::move(signature);
      ch.widgetSignature = shapes;
      ++stats_.materialsComputed;
      changed = true;
    }
    ordered.push_back(&ch.values);
  }
  if (changed) last_ = std::make_shared<const NmdVolume>(assemble(grid, materials, ordered));
  stats_.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return last_;
}

NmdVolume computeNmd(const Volume& volume, const TransferFunction& tf,
                     const std::vector<std::string>& materials, const NmdOptions& options,
                     int threads) {
  const MaterialClassifiers classifiers(tf);
  std::vector<std::vector<float>> perVoxel;
  for (const std::string& m : materials)
    perVoxel.push_back(materialProbabilities(volume, classifiers, m));
  return nmdFromProbabilities(NmdGrid::forVolume(volume.dims(), options), materials, perVoxel,
                              threads);
}

NmdVolume nmdFromProbabilities(const NmdGrid& grid, const std::vector<std::string>& materials,
                               const std::vector<std::vector<float>>& perVoxel, int threads) {
  std::vector<std::vector<std::uint8_t>> channels;
  for (const std::vector<float>& p : perVoxel)
    channels.push_back(quantiseNmd(blockAverages(p, grid, threads)));
  std::vector<const std::vector<std::uint8_t>*> ordered;
  for (const auto& c : channels) ordered.push_back(&c);
  return assemble(grid, materials, ordered);
}

}  // namespace easel
