#include "app/viewer/viewer_panel.h"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <glm/geometric.hpp>

namespace easel {

ViewerPanel::ViewerPanel(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written beside the user's files
  ImGui::StyleColorsDark();
  // Installed after the viewer's own callbacks, which the backend chains to.
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
}

ViewerPanel::~ViewerPanel() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool ViewerPanel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }

namespace {

// The patient's axes in the lower left corner, as the camera sees them: L (+x), P (+y) and
// S (+z) at the tips in LPS, R, A and I faint at the opposite ends.
void drawOrientationAxes(const Camera& camera) {
  const CameraBasis b = cameraBasis(camera);
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(48.0f, size.y - 48.0f);
  const float length = 32.0f;
  const struct {
    glm::dvec3 axis;
    const char *positive, *negative;
    ImU32 colour;
  } axes[] = {{{1, 0, 0}, "L", "R", IM_COL32(230, 80, 80, 255)},
              {{0, 1, 0}, "P", "A", IM_COL32(80, 210, 80, 255)},
              {{0, 0, 1}, "S", "I", IM_COL32(90, 140, 240, 255)}};
  for (const auto& a : axes) {
    const ImVec2 d(float(glm::dot(a.axis, b.right)) * length,
                   -float(glm::dot(a.axis, b.up)) * length);
    draw->AddLine(centre, ImVec2(centre.x + d.x, centre.y + d.y), a.colour, 2.0f);
    draw->AddText(ImVec2(centre.x + 1.25f * d.x - 4.0f, centre.y + 1.25f * d.y - 7.0f), a.colour,
                  a.positive);
    draw->AddText(ImVec2(centre.x - 1.25f * d.x - 4.0f, centre.y - 1.25f * d.y - 7.0f),
                  (a.colour & 0x00FFFFFFu) | 0x80000000u, a.negative);
  }
}

}  // namespace

bool ViewerPanel::openSection(const std::string& name) {
  if (name == "scene") openScene_ = true;
  else if (name == "clipping") openClipping_ = true;
  else if (name == "reconstruction") openFeatures_ = true;
  else if (name == "tf") openTfEditor();
  else return false;
  return true;
}

PanelActions ViewerPanel::draw(double frameMs, ProgressiveQuality& quality, RenderJob* job,
                               const PanelFiles& files, const Camera& camera,
                               ABufferControls* abuffer, TfEditorControls* tf,
                               SceneControls* scene, FeatureControls* features,
                               ClipControls* clip, int grabbedCropFace) {
  PanelActions a;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("Easel", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_MenuBar);
  bool openDialog = false, shotDialog = false, sceneDialog = false;
  if (ImGui::BeginMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open...", nullptr, false, !files.loading)) openDialog = true;
      if (files.recent && ImGui::BeginMenu("Recent", !files.recent->empty() && !files.loading)) {
        for (const OpenRequest& r : *files.recent)
          if (ImGui::MenuItem(r.label().c_str())) a.open = r;
        ImGui::EndMenu();
      }
      if (ImGui::MenuItem("Save screenshot...")) shotDialog = true;
      if (ImGui::MenuItem("Save scene...")) sceneDialog = true;
      ImGui::EndMenu();
    }
    ImGui::EndMenuBar();
  }
  if (openDialog) openDialog_.open();
  if (auto chosen = openDialog_.draw()) a.open = std::move(*chosen);
  if (shotDialog) shotDialog_.open(shotPath_);
  const auto shotSize = [this] {
    ImGui::Text("The rendered image at full quality, drawn again at this size (PNG)");
    ImGui::InputInt2("width, height", shotSize_);
    shotSize_[0] = std::clamp(shotSize_[0], 16, 8192);
    shotSize_[1] = std::clamp(shotSize_[1], 16, 8192);
  };
  if (auto chosen = shotDialog_.drawFile(shotSize)) {
    shotPath_ = chosen->string();
    a.saveScreenshot = shotPath_;
    a.shotWidth = shotSize_[0];
    a.shotHeight = shotSize_[1];
  }
  if (sceneDialog) sceneDialog_.open(scenePath_);
  const auto sceneNote = [] {
    ImGui::Text("The session (camera, settings, controls) as a scene `easel render` draws");
  };
  if (auto chosen = sceneDialog_.drawFile(sceneNote)) {
    scenePath_ = chosen->string();
    a.saveScene = scenePath_;
  }
  if (files.loading) {
    ImGui::Text("opening %s: %s", files.loadingInput.c_str(), files.stage.c_str());
    ImGui::ProgressBar(float(files.fraction), ImVec2(260.0f, 0.0f));
    ImGui::SameLine();
    if (ImGui::Button("cancel")) a.cancelLoad = true;
  }
  if (!files.deriving.empty()) {
    // No progress to report (the derivation has no checkpoints): a pulse shows it is alive.
    const float pulse = 0.5f + 0.5f * std::sin(float(ImGui::GetTime()) * 4.0f);
    ImGui::Text("deriving %s...", files.deriving.c_str());
    ImGui::ProgressBar(pulse, ImVec2(260.0f, 0.0f), "");
    ImGui::SameLine();
    if (ImGui::Button("cancel##derive")) a.cancelDerived = true;
  }
  if (!files.error.empty()) ImGui::OpenPopup("Error");
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(480.0f);
    ImGui::TextUnformatted(files.error.c_str());
    ImGui::PopTextWrapPos();
    ImGui::Text("The current scene is kept.");
    if (ImGui::Button("OK")) {
      a.errorDismissed = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  ImGui::Text("frame %.1f ms, quality: %s%s", frameMs, quality.current().name().c_str(),
              quality.full() ? "" : " (refining)");
  float target = float(quality.targetMs());
  if (ImGui::SliderFloat("target ms", &target, 5.0f, 500.0f, "%.0f", ImGuiSliderFlags_Logarithmic))
    quality.setTargetMs(target);
  const StandardView views[] = {StandardView::Anterior, StandardView::Posterior,
                                StandardView::Left,     StandardView::Right,
                                StandardView::Superior, StandardView::Inferior};
  for (int i = 0; i < 6; ++i) {
    if (i % 3) ImGui::SameLine();
    if (ImGui::Button(standardViewName(views[i]))) a.view = views[i];
  }
  ImGui::SameLine();
  if (ImGui::Button("reset")) a.reset = true;
  if (job && job->roiDeEmphasis()) {
    ImGui::Separator();
    ImGui::Text("regions of interest");
    DistanceDeEmphasis& e = job->roi.deEmphasis;
    float margin = float(e.margin), floor = float(e.floor);
    if (ImGui::SliderFloat("margin mm", &margin, 0.0f, 100.0f, "%.1f")) {
      e.margin = margin;
      a.changed = true;
    }
    a.active |= ImGui::IsItemActive();
    if (ImGui::SliderFloat("floor", &floor, 0.0f, 1.0f, "%.2f")) {
      e.floor = floor;
      a.changed = true;
    }
    a.active |= ImGui::IsItemActive();
    int mode = int(e.mode);
    if (ImGui::Combo("de-emphasis", &mode, "opacity\0saturation\0both\0")) {
      e.mode = DeEmphasis(mode);
      a.changed = true;
    }
  }
  if (job && job->vesselShift.field) {
    ImGui::Separator();
    float k = float(job->vesselShift.strength);
    if (ImGui::SliderFloat("vessel shift", &k, 0.0f, 1.0f, "%.2f")) {
      job->vesselShift.strength = k;
      a.changed = true;
    }
    a.active |= ImGui::IsItemActive();
  }
  if (scene) {
    scene->open = std::exchange(openScene_, false);
    const SceneSectionResult r = drawSceneSection(*scene);
    a.sceneChanged = r.changed;
    a.active |= r.active;
    a.editVolume = r.editVolume;
  }
  if (clip) {
    clip->open = std::exchange(openClipping_, false);
    const ClipSectionResult r = drawClipSection(*clip);
    a.changed |= r.changed;
    a.active |= r.active;
  }
  if (features) {
    features->open = std::exchange(openFeatures_, false);
    FeatureSectionResult r = drawFeatureSection(*features, featureState_);
    a.changed |= r.changed;
    a.active |= r.active;
    a.reconstructionChanged = r.reconstructionChanged;
    a.conditions = std::move(r.conditions);
    if (!r.error.empty()) a.tfError = r.error;
  }
  if (abuffer && drawABufferSection(*abuffer)) a.changed = true;
  if (tf) {
    const TfEditorSectionResult r = drawTfEditorSection(*tf, tfState_);
    a.active |= r.active;
    if (!r.error.empty()) a.tfError = r.error;
    a.tfCanvas = r.canvas;
  }
  a.answer = drawUnsavedPrompt(files.unsavedPrompt, tfState_, &a.answerFile);
  ImGui::End();
  drawOrientationAxes(camera);
  if (clip && clip->clipping->cropBox && *clip->showHandles) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    drawCropBoxOverlay(camera, int(size.x), int(size.y), *clip->clipping->cropBox,
                       grabbedCropFace);
  }
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return a;
}

}  // namespace easel
