#pragma once
// The interactive window (issue 9): GLFW + OpenGL 4.5 + the ImGui panel over the same
// raycasters the headless path uses, so what it shows is what `easel render` draws. Left drag
// orbits, scroll zooms, R resets, Esc quits; files open from File > Open, the recent list or
// by dropping them on the window, loading off the render thread (a failure keeps the current
// scene and shows the error). Frames follow the progressive quality ladder.
#include <string>

#include "app/viewer/scene_loader.h"

namespace easel {

struct ViewerConfig {
  std::string input = "phantom:torso";
  std::string series;      // the input folder's DICOM series to open (empty: most slices)
  std::string screenshot;  // written on exit: the rendered image at full quality, no panel
  std::string script;      // app/viewer/event_script.h
  std::string saveScene;   // on exit: the session as a scene `easel render` reproduces
  bool exitAfterFirstFrame = false;  // exit once at full quality (after the script)
  bool frameLog = false;             // print each frame's rung, size, step and time
  bool panel = true;
  double targetMs = 50.0;
  std::string recentFile;  // empty: RecentFiles::defaultFile()
  SceneLoadFunction load;  // request -> what to draw (the CLI applies its options there)
};

// Throws easel::Error for what makes opening the first input or the script fail.
void runViewer(const ViewerConfig& config);

}  // namespace easel
