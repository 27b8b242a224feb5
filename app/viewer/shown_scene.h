#pragma once
// The scene the viewer window shows (app/viewer/viewer_window.cpp): the loaded frame (single,
// fused or hybrid) and the renderer that draws it, the transfer-function editors, the scene
// panel's edits and the off-thread derivation of an edit's meta-data; and what the window does
// with them: showing a loaded scene, applying the editor's and the scene panel's edits, saving
// the session and the edited functions.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/viewer/derived_data_task.h"
#include "app/viewer/scene_edits.h"
#include "app/viewer/scene_loader.h"
#include "app/viewer/tf_editor.h"
#include "data/image.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "fusion/render/fused_raycaster.h"
#include "renderer/raycast/gpu_raycaster.h"

namespace easel {

// Why a scene has no transfer-function editor.
extern const char kNoEditor[];

// The scene on screen and the raycaster that draws it (a new one per scene: its textures and
// programs belong to the scene's volume and functions).
struct Shown {
  ViewerScene scene;
  std::unique_ptr<GpuRaycaster> raycaster;
  std::unique_ptr<FusedRaycaster> fusedRaycaster;
  std::unique_ptr<ABufferRenderer> abuffer;
  ABufferOptions abufferOptions;
  ABufferStats abufferStats;
  RenderSettings full;  // the scene's quality; the job's settings hold the current rung's
  // The transfer-function editor of a single-volume scene with a 1D function (null otherwise:
  // kNoEditor says why), and the editor revision the job's table was baked from.
  std::unique_ptr<TfEditor> editor;
  std::uint64_t bakedRevision = 0;
  // Fused and hybrid scenes: the scene panel's edits, and one editor per volume with a 1D
  // function; `editor` holds the edited volume's (editorVolume), the others wait in `parked`.
  std::unique_ptr<SceneEdits> edits;
  SceneEdits applied;  // the edits last drawn: what an edit that cannot be drawn returns to
  std::vector<std::unique_ptr<TfEditor>> parked;
  int editorVolume = -1;
  bool conditionsEdited = false;  // the frame's function has new conditions (no editor)
  // Single-volume scenes: the editor of the other canvas (1D or value x gradient) after a
  // switch, with its history; and whether the function drawn came from a switch.
  std::unique_ptr<TfEditor> otherCanvas;
  bool canvasSwitched = false;
  // Single-volume scenes: the meta-data an edit needs, derived off the render thread. Last, so
  // it is destroyed (waiting for a running derivation) before the volume it reads.
  std::unique_ptr<DerivedDataTask> derived = std::make_unique<DerivedDataTask>();
  bool dirtyEditor() const {
    if (editor && editor->dirty()) return true;
    if (otherCanvas && otherCanvas->dirty()) return true;
    return std::any_of(parked.begin(), parked.end(), [](const auto& e) { return e && e->dirty(); });
  }
  RenderSettings& settings() {
    if (scene.hybrid) return scene.hybrid->job.fused.settings;
    return scene.fused ? scene.fused->job.settings : scene.single->job.settings;
  }
  Camera& camera() {
    if (scene.hybrid) return scene.hybrid->job.fused.camera;
    return scene.fused ? scene.fused->job.camera : scene.single->job.camera;
  }
  // The scene's world bounds, found again only when the scene changes (show, applySceneEdits):
  // a fused scene's are a pass over every mesh vertex, too much for every frame.
  const Bounds& bounds() const { return bounds_; }
  void updateBounds() {
    if (scene.hybrid)
      bounds_ = fusedWorldBounds(scene.hybrid->loaded.job);
    else
      bounds_ =
          scene.fused ? fusedWorldBounds(scene.fused->job) : scene.single->volume->worldBounds();
  }
  const Scene& source() const {
    if (scene.hybrid) return scene.hybrid->loaded.scene;
    return scene.fused ? scene.fused->scene : scene.single->scene;
  }
  Image draw(double* ms) {
    if (scene.hybrid) {
      Image img = abuffer->render(scene.hybrid->job, abufferOptions, &abufferStats);
      *ms = abufferStats.totalMilliseconds();
      return img;
    }
    if (scene.fused) {
      FusedStats stats;
      Image img = fusedRaycaster->render(scene.fused->job, &stats);
      *ms = stats.dispatchMilliseconds;
      return img;
    }
    RaycastStats stats;
    Image img = raycaster->render(scene.single->job, &stats);
    *ms = stats.dispatchMilliseconds;
    return img;
  }

 private:
  Bounds bounds_{};
};

// The scene as the window shows it at width x height: its renderer, its editors (the first
// volume with a 1D function of a fused or hybrid scene is edited) and the scene panel's edits.
Shown show(ViewerScene scene, int width, int height);
// Shows volume i's function in the editor (the current one is parked with its undo history).
void editVolume(Shown& s, int i);
// The scene panel's edits into the job drawn; a scene whose meshes become translucent (or all
// opaque again) moves to the A-buffer renderer (or back), so the window draws what `easel
// render` draws for the saved session. An edit that cannot be drawn throws easel::Error.
void applySceneEdits(Shown& s);
// Whether drawing `tf` with this reconstruction needs meta-data derived from the whole volume.
bool needsDerived(const TransferFunction& tf, Reconstruction r);
// Starts deriving for `tf` (false while a derivation runs: the caller asks again later).
bool startDerived(Shown& s, TransferFunction tf, Reconstruction r, std::uint64_t tag);
// Rebakes the frame's table when the editor's function changed; true then. A function that
// needs derived meta-data starts their derivation instead (false). An edit the frame cannot
// draw is undone and reported (easel::Error).
bool applyEditor(Shown& shown);
// The session as a scene `easel render` reproduces: the scene with the window's camera, full
// settings and the panel's control values.
void saveSession(const Shown& shown, const Camera& camera, const std::string& path);
// Whether the editor can move a single volume's function between 1D and value x gradient (a
// one-channel volume without vessel shifts).
bool canSwitchCanvas(const Shown& s);
// Moves the editor to the canvas over `axes` (Value or ValueGradient): back to the other
// editor when it has that canvas, else a new one over the function converted
// (app/viewer/tf_convert.h; the 2D canvas' histogram is counted here, a pass over the volume).
// Throws easel::Error when the scene cannot switch.
void switchCanvas(Shown& s, WidgetAxes axes);
// Saves the shown editor's function to `file` and every other unsaved one beside it
// (FILE-volume-N.json, N the volume's scene entry); returns the files written.
std::string saveEditors(Shown& s, const std::string& file);

}  // namespace easel
