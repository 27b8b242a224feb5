// Hessian eigenvalues on the CTA aorta crop (shared data) against two Python references run in
// the same test (tests/peers/skimage_hessian.py), at sigma 1.5, 2.12 and 3 mm (sigma1 = 1.5 mm,
// 3 scales; the crop has 1.5 mm voxels, so 1, 1.41 and 2 voxels):
//  - scipy.ndimage Gaussian-derivative filters, the method Easel implements: Pearson r >= 0.9999
//    per eigenvalue image, and spreads in the ratio sigma_voxels^2 within 0.5% (they differ in
//    the derivative kernels' normalisation, ~0.1%, and float storage).
//  - skimage.feature.hessian_matrix, the reference, which smooths and then takes finite
//    differences (np.gradient twice) and does not normalise by sigma^2. Its [1 0 -2 0 1] / 4
//    stencil attenuates the fine scales a Gaussian derivative keeps, so at 1 voxel no
//    Gaussian-derivative Hessian reaches the r >= 0.99 against it: scipy's own reaches
//    0.956-0.975 (recorded by the script). The bar is therefore 0.99 where that ceiling allows
//    it, else the ceiling less 0.002.
// Correlations are over the interior, 4 sigma from every face, beyond both filters' edge rules.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "classify/vesselness.h"
#include "data/io/load_volume.h"
#include "tests/support/data_root.h"

namespace easel {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<float> readFloats(const fs::path& p, std::size_t n) {
  std::vector<float> v(n);
  std::ifstream f(p, std::ios::binary);
  f.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(float)));
  if (!f || f.peek() != std::char_traits<char>::eof()) v.clear();
  return v;
}

// Pearson correlation of (x, y) pairs, accumulated in double.
struct Pearson {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  void add(double x, double y) {
    n += 1, sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  double vx() const { return sxx - sx * sx / n; }
  double vy() const { return syy - sy * sy / n; }
  double r() const { return (sxy - sx * sy / n) / std::sqrt(vx() * vy()); }
  double sdRatio() const { return std::sqrt(vx() / vy()); }
};

// Runs `command` through the shell; its exit status.
int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return status == -1 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(VesselnessData, HessianEigenvaluesAgainstScipyAndScikitImage) {
  EASEL_REQUIRE_DATA(path, "cta-aorta-chest-totalseg/aorta_crop/ct_cropped.nii.gz");
  if (shell("/usr/bin/python3 -c 'import skimage' > /dev/null 2>&1") != 0) {
    if (test::runningInCi())
      FAIL() << "CI=true but /usr/bin/python3 cannot import skimage "
                "(Debian package python3-skimage)";
    GTEST_SKIP() << "/usr/bin/python3 cannot import skimage: install python3-skimage";
  }
  const Volume volume = loadVolume(path);
  const ScalarGrid grid = physicalValues(volume);
  const glm::dvec3 spacing = grid.spacing();
  // skimage's sigma and np.gradient are in voxels: one sigma for all axes needs isotropic voxels.
  ASSERT_NEAR(spacing.y, spacing.x, 1e-6 * spacing.x);
  ASSERT_NEAR(spacing.z, spacing.x, 1e-6 * spacing.x);
  VesselnessOptions o;
  o.sigma1 = 1.5;
  o.scales = 3;
  const std::vector<double> sigmas = o.sigmas();

  const fs::path work = test::outputDir() / "vesselness-skimage";
  fs::remove_all(work);
  fs::create_directories(work);
  std::ostringstream cmd;
  cmd << "/usr/bin/python3 '" << (test::sourceRoot() / "tests/peers/skimage_hessian.py").string()
      << "' --nifti '" << path.string() << "' --out-dir '" << work.string() << "' --sigmas";
  for (double s : sigmas) cmd << ' ' << s / spacing.x;
  cmd << " --gaussian-derivatives 2> '" << (work / "peer.log").string() << "'";
  const int rc = shell(cmd.str());
  ASSERT_EQ(rc, 0) << "skimage_hessian.py failed (exit " << rc
                   << "): " << readText(work / "peer.log") << "\ncommand: " << cmd.str();
  const nlohmann::json header = nlohmann::json::parse(readText(work / "skimage_hessian.json"));
  ASSERT_EQ(header.at("dims").get<std::vector<int>>(),
            (std::vector<int>{grid.dims[0], grid.dims[1], grid.dims[2]}));
  ASSERT_EQ(header.at("scales").size(), sigmas.size());

  const std::size_t n = grid.count();
  for (std::size_t si = 0; si < sigmas.size(); ++si) {
    const double sigma = sigmas[si];
    const HessianGrids h = hessian(grid, sigma);
    const nlohmann::json& scale = header["scales"][si];
    auto readAll = [&](const char* key) {
      std::vector<std::vector<float>> all;
      for (const auto& file : scale.at(key)) {
        all.push_back(readFloats(work / file.get<std::string>(), n));
        if (all.back().size() != n) ADD_FAILURE() << file << " does not hold " << n << " floats";
      }
      return all;
    };
    const std::vector<std::vector<float>> ski = readAll("files"),
                                          gd = readAll("gaussian_derivative_files");
    ASSERT_EQ(ski.size(), 3u);
    ASSERT_EQ(gd.size(), 3u);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(ski[std::size_t(c)].size(), n);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(gd[std::size_t(c)].size(), n);
    const std::vector<double> ceiling =
        scale.at("skimage_vs_gaussian_derivative_r").get<std::vector<double>>();
    ASSERT_EQ(ceiling.size(), 3u);
    const int margin = int(std::ceil(4.0 * sigma / spacing.x));
    Pearson rSki[3], rGd[3];
    for (int k = margin; k < grid.dims[2] - margin; ++k)
      for (int j = margin; j < grid.dims[1] - margin; ++j)
        for (int i = margin; i < grid.dims[0] - margin; ++i) {
          const std::size_t v = grid.index(i, j, k);
          const glm::dvec3 e = symmetricEigenvalues(h.xx.v[v], h.yy.v[v], h.zz.v[v], h.xy.v[v],
                                                    h.xz.v[v], h.yz.v[v]);
          for (std::size_t c = 0; c < 3; ++c) {
            rSki[c].add(e[int(c)], ski[c][v]);
            rGd[c].add(e[int(c)], gd[c][v]);
          }
        }
    ASSERT_GT(rSki[0].n, 1000.0);
    for (std::size_t c = 0; c < 3; ++c) {
      const double bar = std::min(0.99, ceiling[c] - 0.002);
      // Easel's values are per mm^2 times sigma^2, skimage's per voxel^2: the ratio of standard
      // deviations would be sigma_voxels^2 for equal derivatives; skimage's stencil is lower.
      std::cout << std::fixed << std::setprecision(6) << "sigma " << sigma << " mm ("
                << sigma / spacing.x << " voxels), eigenvalue " << c + 1
                << ": r(skimage) = " << rSki[c].r() << " (bar " << bar
                << ", scipy Gaussian derivatives vs skimage " << ceiling[c]
                << "), r(scipy Gaussian derivatives) = " << rGd[c].r()
                << ", sd(easel) / sd(skimage) = " << rSki[c].sdRatio()
                << ", sd(easel) / sd(scipy) = " << rGd[c].sdRatio() << ", "
                << std::llround(rSki[c].n) << " interior voxels\n";
      EXPECT_GE(rSki[c].r(), bar) << "sigma " << sigma << " mm, eigenvalue " << c + 1;
      EXPECT_GE(rGd[c].r(), 0.9999) << "sigma " << sigma << " mm, eigenvalue " << c + 1;
      // Same derivatives up to the kernels' normalisation: the spread is scipy's (per voxel^2)
      // times sigma_voxels^2, which checks the sigma^2 normalisation and the mm units.
      const double sv = sigma / spacing.x;
      EXPECT_NEAR(rGd[c].sdRatio() / (sv * sv), 1.0, 0.005) << "sigma " << sigma << " mm";
    }
  }
  fs::remove_all(work);
}

}  // namespace
}  // namespace easel
