#pragma once
// The viewer's Dear ImGui panel: the frame time and quality rung (the speed/accuracy trade,
// visible and under the user's control through the target frame time), the standard views,
// and the controls of the features the frame draws (region-of-interest de-emphasis, vessel
// shift strength). Owns the ImGui context and its GLFW + OpenGL 3 backends for one window.
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/abuffer_panel.h"
#include "app/viewer/file_dialog.h"
#include "app/viewer/progressive_quality.h"
#include "app/viewer/clip_panel.h"
#include "app/viewer/feature_panel.h"
#include "app/viewer/scene_panel.h"
#include "app/viewer/tf_editor_panel.h"
#include "data/standard_views.h"
#include "renderer/render_job.h"

struct GLFWwindow;

namespace easel {

// The window's file state the panel shows: a load in progress, the recent files, an error.
struct PanelFiles {
  bool loading = false;
  double fraction = 0.0;
  std::string stage, loadingInput;
  const std::vector<OpenRequest>* recent = nullptr;
  std::string error;  // shown in a dialog until dismissed
  std::string deriving;  // non-empty: what an edit's meta-data derivation computes
  // Non-empty ("opening X", "closing the window"): the unsaved transfer-function changes prompt.
  std::string unsavedPrompt;
};

struct PanelActions {
  std::optional<OpenRequest> open;  // File > Open (the browser, the series picker) or Recent
  bool cancelLoad = false;
  bool cancelDerived = false;  // the derivation's edit is undone
  bool errorDismissed = false;
  std::optional<std::string> saveScreenshot;  // File > Save screenshot, at shotWidth x shotHeight
  int shotWidth = 0, shotHeight = 0;
  std::optional<std::string> saveScene;  // File > Save scene: the session
  std::optional<StandardView> view;
  bool reset = false;
  bool changed = false;               // a control changed the job: redraw
  bool active = false;                // a control is being dragged: draw coarse
  std::optional<std::string> answer;  // the unsaved-changes prompt: save, discard or cancel
  std::string answerFile;             // save: where
  std::string tfError;                // a TF file that could not be saved or loaded
  bool sceneChanged = false;          // the scene section edited an object: apply the edits
  int editVolume = -1;                // >= 0: the editor is to show this volume's function
  std::optional<SpatialConditions> conditions;  // the function's new spatial conditions
  bool reconstructionChanged = false;  // standard <-> boundary-aware (the settings are edited)
  std::optional<WidgetAxes> tfCanvas;  // the editor's canvas asked for (1D, value x gradient)
};

class ViewerPanel {
 public:
  explicit ViewerPanel(GLFWwindow* window);
  ~ViewerPanel();
  ViewerPanel(const ViewerPanel&) = delete;
  ViewerPanel& operator=(const ViewerPanel&) = delete;

  // Builds and draws the panel over the current framebuffer. `job` may be null (fused scenes:
  // no per-volume controls yet).
  // `camera` orients the patient axes drawn in the window's lower left corner. `abuffer` (hybrid
  // scenes) shows the A-buffer section; `tf` the transfer-function editor's.
  PanelActions draw(double frameMs, ProgressiveQuality& quality, RenderJob* job,
                    const PanelFiles& files, const Camera& camera,
                    ABufferControls* abuffer = nullptr, TfEditorControls* tf = nullptr,
                    SceneControls* scene = nullptr, FeatureControls* features = nullptr,
                    ClipControls* clip = nullptr, int grabbedCropFace = -1);
  // Whether ImGui wants the mouse (the pointer is over the panel): the camera ignores it then.
  bool wantsMouse() const;
  // Opens the collapsed "Transfer function" section on the next frame (a script's tf show).
  void openTfEditor() { tfState_.openRequested = true; }
  // Opens a collapsed section on the next frame (scripts): "scene", "clipping",
  // "reconstruction" or "tf"; false for another name.
  bool openSection(const std::string& name);

 private:
  FileDialog openDialog_{FileDialogMode::Open, "Open"};
  FileDialog shotDialog_{FileDialogMode::Save, "Save screenshot", ".png"};
  FileDialog sceneDialog_{FileDialogMode::Save, "Save scene", ".json"};
  // Where the save dialogs open: the last file saved (first: in the working directory).
  std::string shotPath_ = "easel-screenshot.png", scenePath_ = "easel-session.json";
  int shotSize_[2] = {1024, 1024};
  TfEditorPanelState tfState_;
  FeaturePanelState featureState_;
  bool openScene_ = false, openClipping_ = false, openFeatures_ = false;
};

}  // namespace easel
