#include "classify/condition_measure.h"

#include <cmath>

#include "data/error.h"
#include "tf/condition_program.h"
#include "tf/labels.h"

namespace easel {

std::vector<double> subjectOpacityByRegion(const Volume& volume, const TransferFunction& tf,
                                           const NmdVolume* nmd, const std::string& subject,
                                           const Volume& regions, int regionCount) {
  if (regions.dims() != volume.dims())
    throw Error("the region labels '" + regions.source + "' are not on the grid of '" +
                volume.source + "'");
  const std::string label = canonicalLabel(subject);
  std::vector<const Widget*> widgets;
  for (const Widget& w : tf.widgets())
    if (!w.label.empty() && canonicalLabel(w.label) == label) widgets.push_back(&w);
  if (widgets.empty())
    throw Error("the transfer function has no widget labelled '" + subject + "'");
  const ConditionProgram program = ConditionProgram::compile(tf.conditions);
  if (!program.empty() && (!nmd || nmd->materials != program.materials))
    throw Error("measuring conditioned opacity needs the NMD of the function's rules");
  int rule = -1;
  for (std::size_t r = 0; r < program.subjects.size(); ++r)
    if (program.subjects[r] == label) rule = int(r);

  std::vector<double> sums(std::size_t(regionCount), 0.0);
  const auto& d = volume.dims();
  double values[kMaxConditionMaterials], factors[kMaxConditionRules];
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const long long r = std::llround(regions.stored(i, j, k));
        if (r < 0 || r >= regionCount) continue;
        const double x = volume.value(i, j, k);
        if (!std::isfinite(x)) continue;
        double factor = 1.0;
        if (rule >= 0) {
          nmd->sample({i, j, k}, values);
          program.factors(values, factors);
          factor = factors[rule];
        }
        for (const Widget* w : widgets) {
          double a = w->opacityAt(x);
          if (!(a > 0.0)) continue;
          glm::dvec3 rgb = w->colourAt(x);
          deEmphasise(program, factor, rgb, a);
          sums[std::size_t(r)] += a;
        }
      }
  return sums;
}

}  // namespace easel
