// easel info PATH: what a study is, before anyone renders it.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/commands.h"
#include "data/io/dicom_series.h"
#include "data/io/load_volume.h"
#include "data/volume_report.h"
#include "renderer/frame_setup.h"

namespace easel::app {

void addInfoCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string input, series;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print dimensions, voxel type, spacing, bounds, orientation, values, histogram");
  cmd->add_option("input", o->input, "Volume file, DICOM directory or phantom:NAME")->required();
  cmd->add_option("--series", o->series, "DICOM SeriesInstanceUID to load from a directory");
  cmd->callback([o, &exitCode] {
    if (std::filesystem::is_directory(o->input)) {
      const auto series = listDicomSeries(o->input);
      if (series.size() > 1) {
        std::printf("DICOM directory with %zu series:\n", series.size());
        for (const auto& s : series)
          std::printf("  %-64s %-4s %4d slices  %s\n", s.seriesUid.c_str(), s.modality.c_str(),
                      s.sliceCount, s.description.c_str());
      }
    }
    Scene scene = sceneForInput(o->input);
    scene.volumes[0].series = o->series;
    const Volume v = loadSceneVolume(scene.volumes[0]);
    std::fputs(describeVolume(v).c_str(), stdout);
    exitCode = 0;
  });
}

}  // namespace easel::app
