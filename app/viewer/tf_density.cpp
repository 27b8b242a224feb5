#include "app/viewer/tf_density.h"

#include "data/error.h"
#include "data/joint_histogram.h"
#include "data/value_gradient_histogram.h"

namespace easel {

TfDensityImage tfDensity(const Volume& v, WidgetAxes axes) {
  TfDensityImage d;
  d.volume = &v;
  d.volumeRevision = v.revision();
  d.axes = axes;
  try {
    if (axes == WidgetAxes::TwoChannels) {
      JointHistogram h = jointHistogram(v, 0, 1, kDensityBins, kDensityBins);
      d.x = h.x, d.y = h.y, d.counts = std::move(h.counts);
    } else {
      ValueGradientHistogram h = valueGradientHistogram(v, kDensityBins, kDensityBins);
      d.x = h.x, d.y = h.y, d.counts = std::move(h.counts);
      d.maxGradient = h.maxGradient;
    }
  } catch (const Error&) {
    d.counts.clear();  // a volume without the channels: the canvas goes without it
  }
  return d;
}

EditorData editorData(const Volume& v, const TransferFunction& tf) {
  const WidgetAxes axes = tf.is2D() ? tf.axes() : WidgetAxes::ValueGradient;
  return editorData(v, tf, std::make_shared<const TfDensityImage>(tfDensity(v, axes)));
}

EditorData editorData(const Volume& v, const TransferFunction& tf,
                      std::shared_ptr<const TfDensityImage> density) {
  // The histogram's count found the largest gradient already: the canvas takes it from there.
  return {canvasFor(v, tf, density->maxGradient), std::move(density)};
}

}  // namespace easel
