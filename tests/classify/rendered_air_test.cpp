// The internal-air share as a picture shows it: of the opacity the air contributes to an image
// (composited front to back, so air in front hides air behind it), the part from the pockets
// inside the blood. The CPU reference reports every composited sample; each is attributed to the
// air it samples by the phantom's ground truth. The other widgets are made classifiers, so they
// keep their likelihoods (and the NMD is unchanged) but draw nothing: all opacity is air.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "classify/nmd_cache.h"
#include "data/phantom/air_pocket_phantom.h"
#include "renderer/frame_setup.h"
#include "renderer/reference/reference_raycaster.h"
#include "tests/classify/conditions_test_util.h"

namespace easel {
namespace {

TransferFunction airOnly(const TransferFunction& tf) {
  std::vector<Widget> widgets = tf.widgets();
  for (Widget& w : widgets)
    if (w.label != "air") w.role = WidgetRole::Classifier;
  TransferFunction only(widgets, tf.combineRule(), "air only");
  only.conditions = tf.conditions;
  return only;
}

// Rendered air opacity per AirKind, summed over the pixels of a 64^2 anterior view.
std::array<double, 4> renderedAir(const Volume& v, const Volume& kinds,
                                  const TransferFunction& tf) {
  RenderJob job;
  job.volume = &v;
  job.camera = defaultCamera(v);
  job.settings.width = job.settings.height = 64;
  job.settings.step = 0.5;
  setTransferFunction(job, airOnly(tf));
  NmdCache cache;
  job.nmd = cache.update(v, job.tf, 2);
  std::array<double, 4> sums{};
  const auto& d = v.dims();
  // The sample's air: the corner of its trilinear cell with the largest weight that is air
  // (samples at a pocket's rim lie between air and blood voxels).
  const SampleObserver attribute = [&](const glm::dvec3& p, double added) {
    const glm::dvec3 b = glm::floor(p), f = p - b;
    double best = -1.0;
    int kind = int(AirKind::None);
    for (int n = 0; n < 8; ++n) {
      const glm::ivec3 o(n & 1, (n >> 1) & 1, (n >> 2) & 1);
      const glm::ivec3 q = glm::clamp(glm::ivec3(b) + o, glm::ivec3(0),
                                      glm::ivec3(d[0] - 1, d[1] - 1, d[2] - 1));
      const int k = int(std::lround(kinds.stored(q.x, q.y, q.z)));
      const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
      if (k != int(AirKind::None) && w > best) {
        best = w;
        kind = k;
      }
    }
    sums[std::size_t(kind)] += added;
  };
  for (int y = 0; y < job.settings.height; ++y)
    for (int x = 0; x < job.settings.width; ++x)
      traceReferenceRay(job, cameraRay(job.camera, x, y, 64, 64), attribute);
  return sums;
}

TEST(RenderedAir, AirNearBloodKeepsThePocketsInThePicture) {
  PhantomOptions o;
  o.dims = {96, 96, 96};
  o.noiseHU = 20.0;
  const AirPocketPhantom truth(o);
  const Volume v = truth.sample();
  const Volume kinds = truth.sampleAirKinds();
  auto share = [](const std::array<double, 4>& s) {
    return s[std::size_t(AirKind::PocketInBlood)] / (s[0] + s[1] + s[2] + s[3]);
  };
  const std::array<double, 4> plain = renderedAir(v, kinds, test::airTissueBloodTf());
  const std::array<double, 4> conditioned =
      renderedAir(v, kinds, test::withRules(test::airTissueBloodTf(), {"air near blood"}));
  std::printf("rendered air opacity from the blood pockets: plain %.4f (%.1f of %.1f summed "
              "pixel opacity), conditioned %.4f (%.2f of %.2f)\n",
              share(plain), plain[2], plain[0] + plain[1] + plain[2] + plain[3],
              share(conditioned), conditioned[2],
              conditioned[0] + conditioned[1] + conditioned[2] + conditioned[3]);
  ::testing::Test::RecordProperty("rendered_plain_share", std::to_string(share(plain)));
  ::testing::Test::RecordProperty("rendered_conditioned_share", std::to_string(share(conditioned)));
  EXPECT_LT(share(plain), 0.1);
  EXPECT_GE(share(conditioned), 0.95);
  EXPECT_GT(conditioned[2], 0.0);  // the pockets are still drawn
}

}  // namespace
}  // namespace easel
