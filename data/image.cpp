#include "data/image.h"

#include <algorithm>
#include <cmath>

#include "data/error.h"

namespace easel {

ImageError compareImages(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw Error("cannot compare images of different sizes (" + std::to_string(a.width) + "x" +
                std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                std::to_string(b.height) + ")");
  ImageError e;
  double sum = 0.0;
  std::size_t over = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(double(a.rgba[i][c]) - double(b.rgba[i][c]));
      sum += d * d;
      worst = std::max(worst, d);
    }
    e.maxError = std::max(e.maxError, worst);
    if (worst > 1.0 / 255.0) ++over;
  }
  const double n = double(std::max<std::size_t>(a.rgba.size(), 1));
  e.rmse = std::sqrt(sum / (3.0 * n));
  e.fractionOver1of255 = double(over) / n;
  return e;
}

}  // namespace easel
