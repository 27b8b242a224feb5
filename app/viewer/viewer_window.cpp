#include "app/viewer/viewer_window.h"

#include "renderer/gl/gl.h"  // before GLFW, which must not pull in a system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/viewer/condition_text.h"
#include "app/viewer/derived_data_task.h"
#include "app/viewer/event_script.h"
#include "app/viewer/interaction.h"
#include "app/viewer/pointer_input.h"
#include "app/viewer/progressive_quality.h"
#include "app/viewer/recent_files.h"
#include "app/viewer/scene_edits.h"
#include "app/viewer/scene_panel.h"
#include "app/viewer/script_player.h"
#include "app/viewer/shown_scene.h"
#include "app/viewer/tf_editor.h"
#include "app/viewer/tf_editor_2d.h"
#include "app/viewer/viewer_panel.h"
#include "data/error.h"
#include "data/image.h"
#include "data/io/load_volume.h"
#include "fusion/abuffer/abuffer_renderer.h"
#include "fusion/render/fused_raycaster.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/gpu_raycaster.h"
#include "tf/tf_file.h"

namespace easel {

namespace {

// The window's back buffer as shown (frame and panel), rows top first.
Image readWindow(int width, int height) {
  Image img(width, height);
  std::vector<float> rgba(std::size_t(width) * std::size_t(height) * 4);
  glReadnPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(float)),
                rgba.data());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float* p =
          &rgba[(std::size_t(height - 1 - y) * std::size_t(width) + std::size_t(x)) * 4];
      img.at(x, y) = glm::vec4(p[0], p[1], p[2], 1.0f);
    }
  return img;
}

struct Callbacks {
  ViewerInteraction* ui = nullptr;
  PointerInput* pointer = nullptr;  // the left button's drags: a crop box handle or the camera
  ViewerPanel* panel = nullptr;
  std::string dropped;  // a file dropped on the window, opened by the loop
};

void installCallbacks(GLFWwindow* win, Callbacks* callbacks) {
  glfwSetWindowUserPointer(win, callbacks);
  glfwSetMouseButtonCallback(win, [](GLFWwindow* w, int button, int action, int) {
    auto* c = static_cast<Callbacks*>(glfwGetWindowUserPointer(w));
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    if (action == GLFW_PRESS && !(c->panel && c->panel->wantsMouse())) c->pointer->press(x, y);
    if (action == GLFW_RELEASE) c->pointer->release();
  });
  glfwSetCursorPosCallback(win, [](GLFWwindow* w, double x, double y) {
    static_cast<Callbacks*>(glfwGetWindowUserPointer(w))->pointer->move(x, y);
  });
  glfwSetScrollCallback(win, [](GLFWwindow* w, double, double dy) {
    auto* c = static_cast<Callbacks*>(glfwGetWindowUserPointer(w));
    if (!(c->panel && c->panel->wantsMouse())) c->ui->scroll(dy);
  });
  glfwSetKeyCallback(win, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    auto* c = static_cast<Callbacks*>(glfwGetWindowUserPointer(w));
    if (c->panel && c->panel->wantsMouse()) return;  // typing into the panel
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(w, 1);
    if (key == GLFW_KEY_R) c->ui->reset();
  });
  glfwSetDropCallback(win, [](GLFWwindow* w, int count, const char** paths) {
    if (count > 0) static_cast<Callbacks*>(glfwGetWindowUserPointer(w))->dropped = paths[0];
  });
}

}  // namespace

void runViewer(const ViewerConfig& config) {
  std::vector<ScriptEvent> events;
  if (!config.script.empty()) events = loadEventScript(config.script);  // before any window
  const OpenRequest firstRequest{config.input, config.series};
  ViewerScene first = config.load(firstRequest, Progress{});
  prepareEditorData(first);
  const RenderSettings& s0 = first.hybrid  ? first.hybrid->job.fused.settings
                             : first.fused ? first.fused->job.settings
                                           : first.single->job.settings;
  auto ctx = gl::createWindowContext(s0.width, s0.height, "Easel - " + firstRequest.label(), true);
  GLFWwindow* win = ctx->window();
  Shown shown = show(std::move(first), s0.width, s0.height);

  auto ui = std::make_unique<ViewerInteraction>(shown.camera(), shown.bounds());
  bool cropHandles = true;  // the crop box's faces are dragged in the view
  PointerInput pointer(&shown.full.clipping, &cropHandles);
  pointer.setCamera(ui.get());
  Callbacks callbacks;
  callbacks.ui = ui.get();
  callbacks.pointer = &pointer;
  installCallbacks(win, &callbacks);
  std::unique_ptr<ViewerPanel> panel;
  if (config.panel) panel = std::make_unique<ViewerPanel>(win);  // after ours: it chains them
  callbacks.panel = panel.get();

  std::string warning;
  RecentFiles recent(config.recentFile.empty() ? RecentFiles::defaultFile()
                                               : std::filesystem::path(config.recentFile),
                     &warning);
  if (!warning.empty()) std::fprintf(stderr, "easel: warning: %s\n", warning.c_str());
  SceneLoader loader(config.load);
  PanelFiles files;
  files.recent = &recent.entries();

  ProgressiveQuality quality(config.targetMs);
  ScriptPlayer player(std::move(events));
  gl::Texture texture;  // the frame, blitted to the window through a framebuffer
  glm::ivec2 textureSize(0);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  Image image;
  double lastMs = 0.0;
  bool redraw = true, wantIdle = false, waitLoad = false, quit = false;
  std::string windowShot;  // read back once this frame's panel is drawn
  long frameNumber = 0;
  auto render = [&] {
    shown.settings() = quality.apply(shown.full);
    shown.camera() = ui->camera();
    image = shown.draw(&lastMs);
    // A new texture only when the size changes (a rung of another resolution, a resize): the
    // frames of a drag reuse it.
    if (!texture || image.width != textureSize.x || image.height != textureSize.y) {
      texture = gl::Texture();
      texture = gl::Texture::create2D(GL_RGBA32F, image.width, image.height, image.rgba.size() * 16,
                                      "viewer display image");
      textureSize = {image.width, image.height};
      glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, texture.id(), 0);
    }
    glTextureSubImage2D(texture.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT,
                        image.rgba.data());
    if (config.frameLog)
      std::printf("frame %ld: %s, %dx%d, step %.3g, %.1f ms\n", frameNumber,
                  quality.current().name().c_str(), image.width, image.height,
                  shown.settings().step, lastMs);
    ++frameNumber;
    char title[512];
    std::snprintf(title, sizeof title, "Easel - %s - %.0f ms (%s)",
                  OpenRequest{shown.scene.input, shown.scene.series}.label().c_str(), lastMs,
                  quality.current().name().c_str());
    glfwSetWindowTitle(win, title);
  };
  auto saveScreenshot = [&](const std::string& path) {
    if (!quality.full()) {  // a screenshot is of the full-quality frame
      while (quality.refine()) {
      }
      render();
    }
    writeImage(image, path);
  };
  auto startOpen = [&](const OpenRequest& request) {
    if (loader.start(request)) waitLoad = true;
  };
  // What the unsaved-changes prompt holds back until it is answered: opening `input`, or
  // closing the window. Nothing is discarded without an answer.
  struct Pending {
    bool active = false, close = false;
    OpenRequest input;
  } pending;
  bool closeConfirmed = false;
  // Without a panel only a script still running can answer: otherwise nobody could.
  auto unsaved = [&] {
    if (!shown.dirtyEditor()) return false;
    if (panel || !player.done()) return true;
    std::fprintf(stderr,
                 "easel: unsaved transfer-function changes: discarded (no panel to ask in)\n");
    return false;
  };
  auto open = [&](const OpenRequest& input) {
    if (!waitLoad && !loader.busy() && unsaved()) {
      if (pending.active) return;  // one question at a time
      pending = {true, false, input};
      std::fprintf(stderr, "easel: unsaved transfer-function changes: asking before opening %s\n",
                   input.label().c_str());
      return;
    }
    startOpen(input);
  };
  auto answer = [&](const std::string& button, std::string file) {
    if (!pending.active) {
      std::fprintf(stderr, "easel: warning: '%s' answers no question (nothing is unsaved)\n",
                   button.c_str());
      return;
    }
    const Pending p = pending;
    pending = {};
    const std::string what = p.close ? "closing the window" : "opening " + p.input.label();
    if (button == "cancel") {
      std::fprintf(stderr, "easel: unsaved transfer-function changes: kept (%s cancelled)\n",
                   what.c_str());
      return;
    }
    if (button == "save") {
      if (file.empty()) file = shown.editor->lastFile();
      try {
        if (file.empty()) throw Error("no file to save the transfer function to");
        const std::string written = saveEditors(shown, file);
        std::fprintf(stderr, "easel: unsaved transfer-function changes: saved to %s\n",
                     written.c_str());
      } catch (const Error& e) {
        files.error = std::string("Could not save the transfer function: ") + e.what();
        std::fprintf(stderr,
                     "easel: error: could not save the transfer function: %s (nothing is "
                     "discarded; %s cancelled)\n",
                     e.what(), what.c_str());
        return;
      }
    } else {
      std::fprintf(stderr, "easel: unsaved transfer-function changes: discarded\n");
    }
    if (p.close)
      closeConfirmed = quit = true;
    else
      startOpen(p.input);
  };
  // The editor's canvas switched between 1D and value x gradient.
  auto editorCanvas = [&](WidgetAxes axes) {
    try {
      switchCanvas(shown, axes);
      redraw = true;
    } catch (const Error& e) {
      files.error = e.what();
      std::fprintf(stderr, "easel: error: %s\n", e.what());
    }
  };
  // The editor's script events other than drags (tf_add, tf, answer).
  auto editorEvent = [&](const ScriptEvent& e) {
    if (e.type == ScriptEvent::Type::Answer) return answer(e.text, e.file);
    if (e.type == ScriptEvent::Type::Tf && e.text == "canvas") {
      editorCanvas(*e.mode == "value" ? WidgetAxes::Value : WidgetAxes::ValueGradient);
      return;
    }
    if (e.type == ScriptEvent::Type::Tf && e.text == "show") {
      if (panel) panel->openTfEditor();
      return;
    }
    if (!shown.editor) {
      std::fprintf(stderr, "easel: error: %s: %s\n", e.where.c_str(), kNoEditor);
      return;
    }
    TfEditor& ed = *shown.editor;
    try {
      if (e.type == ScriptEvent::Type::TfAdd) {
        WidgetShape shape = WidgetShape::Gaussian;
        shapeFromName(e.text, &shape);
        if (auto* ed2 = dynamic_cast<TfEditor2D*>(&ed))
          ed2->addWidget(shape, e.value, e.from.y, e.to.y);
        else if (isShape2D(shape))
          throw Error(std::string("a ") + shapeName(shape) +
                      " is a 2D widget; this scene's function is 1D");
        else
          ed.addWidget(shape, e.value, e.to.y);
      } else if (e.text == "undo") {
        ed.undo();
      } else if (e.text == "redo") {
        ed.redo();
      } else if (e.text == "save") {
        ed.save(e.file);
        std::fprintf(stderr, "easel: transfer function saved to %s\n", e.file.c_str());
      } else if (e.text == "load") {
        ed.load(e.file);
      } else if (e.text == "add_point") {
        ed.addPoint(e.widget, e.value);
      } else if (e.text == "remove_point") {
        ed.removePoint(e.widget, e.point);
      } else if (e.text == "combine") {
        CombineRule rule = CombineRule::MaxOpacity;
        combineRuleFromName(e.mode.value_or(""), &rule);
        ed.setCombineRule(rule);
      }
    } catch (const Error& err) {
      files.error = err.what();
      std::fprintf(stderr, "easel: error: %s: %s\n", e.where.c_str(), err.what());
    }
  };
  // Applies the scene panel's (or a script's) edits; one that cannot be drawn is taken back.
  auto sceneEdited = [&] {
    try {
      applySceneEdits(shown);
      shown.applied = *shown.edits;
      redraw = true;
    } catch (const Error& e) {
      *shown.edits = shown.applied;
      for (VolumeEdit& v : shown.edits->volumes()) shown.edits->place(v);
      files.error = std::string("The scene edit was undone: ") + e.what();
      std::fprintf(stderr, "easel: error: the scene edit was undone: %s\n", e.what());
    }
  };
  // New spatial conditions: an edit of the function (through the editor, so undo takes it back,
  // or of the frame's function where the scene has no editor).
  auto setConditions = [&](const SpatialConditions& c) {
    try {
      if (shown.editor) {
        shown.editor->setConditions(c);
      } else {  // no editor: the frame's own function, through the same derivation
        Frame& f = *shown.scene.single;
        c.validate("spatial conditions");
        TransferFunction next = f.transferFunction;
        next.conditions = c;
        if (!startDerived(shown, next, shown.full.reconstruction, 0))
          throw Error("the meta-data of the last edit are still being derived; try again");
      }
    } catch (const Error& e) {
      files.error = std::string("The spatial conditions were not applied: ") + e.what();
      std::fprintf(stderr, "easel: error: the spatial conditions were not applied: %s\n", e.what());
    }
  };
  // Boundary-aware reconstruction switched on or off in shown.full: off at once, on once its
  // features are derived (installDerived); until then the frame stays as it is drawn.
  auto reconstruct = [&] {
    Frame& f = *shown.scene.single;
    const Reconstruction wanted = shown.full.reconstruction;
    shown.full.reconstruction = f.job.settings.reconstruction;
    if (wanted == shown.full.reconstruction) return;
    if (wanted == Reconstruction::Standard) {
      shown.full.reconstruction = wanted;
      f.job.boundary.reset();
      redraw = true;
      return;
    }
    if (!startDerived(shown, f.transferFunction, wanted, shown.editor ? shown.bakedRevision : 0)) {
      files.error = "The meta-data of the last edit are still being derived; try again.";
      std::fprintf(stderr,
                   "easel: error: boundary-aware reconstruction: the meta-data of the "
                   "last edit are still being derived; try again\n");
    }
  };
  // A finished derivation: its function and meta-data are drawn from now on, unless it was
  // cancelled, failed, or the frame cannot draw it; then the editor returns to the function
  // drawn and the error is reported.
  auto installDerived = [&] {
    if (!shown.scene.single) return;
    std::optional<DerivedDataTask::Result> r = shown.derived->take();
    if (!r) return;
    Frame& f = *shown.scene.single;
    f.nmdCache = std::move(r->cache);
    auto revert = [&] {
      if (!shown.editor) return;
      shown.editor->endDrag();
      while (!(shown.editor->tf() == f.transferFunction) && shown.editor->canUndo())
        shown.editor->undo();
      shown.bakedRevision = shown.editor->revision();
    };
    const bool reconstruction = r->reconstruction != shown.full.reconstruction;
    auto report = [&](const std::string& what) {
      const std::string head = reconstruction ? "boundary-aware reconstruction is off"
                                              : "the transfer-function edit was undone";
      files.error = head + ": " + what;
      std::fprintf(stderr, "easel: error: %s: %s\n", head.c_str(), what.c_str());
    };
    if (r->cancelled) {
      revert();
      std::fprintf(stderr, "easel: deriving %s cancelled: the frame is kept as it was\n",
                   shown.derived->what().c_str());
      return;
    }
    if (!r->error.empty()) {
      revert();
      report(r->error);
      return;
    }
    if (shown.editor && r->tag < shown.bakedRevision) return;  // a later edit is drawn already
    const TransferFunction keptTf = f.transferFunction;
    const auto keptNmd = f.job.nmd;
    const auto keptBoundary = f.job.boundary;
    const Reconstruction keptReconstruction = shown.full.reconstruction;
    try {
      f.transferFunction = r->tf;
      setTransferFunction(f.job, r->tf);
      f.job.nmd = r->nmd;
      f.job.boundary = r->boundary;
      shown.full.reconstruction = r->reconstruction;
      f.job.settings = quality.apply(shown.full);
      f.job.checkSupported();
    } catch (const Error& e) {
      f.transferFunction = keptTf;
      setTransferFunction(f.job, keptTf);
      f.job.nmd = keptNmd;
      f.job.boundary = keptBoundary;
      shown.full.reconstruction = keptReconstruction;
      f.job.settings = quality.apply(shown.full);
      revert();
      report(e.what());
      return;
    }
    if (shown.editor && r->tag > 0) shown.bakedRevision = r->tag;
    if (!shown.editor && !(r->tf == keptTf)) shown.conditionsEdited = true;
    redraw = true;
  };
  // The clipping section's script events: a cut the renderers refuse is reported, not drawn.
  auto clipEvent = [&](const ScriptEvent& e) {
    Clipping next = shown.full.clipping;
    if (e.type == ScriptEvent::Type::CropBox) {
      if (e.off)
        next.cropBox.reset();
      else
        next.cropBox = CropBox{e.a, e.b};
    } else if (e.off) {
      next.planes.clear();
    } else {
      next.planes.push_back({e.a, e.b});
    }
    if (const std::string why = next.problem(); !why.empty()) {
      files.error = "The cut was not applied: " + why;
      std::fprintf(stderr, "easel: error: %s: the cut was not applied: %s\n", e.where.c_str(),
                   why.c_str());
      return;
    }
    shown.full.clipping = next;
    redraw = true;
  };
  // The reconstruction and conditions section's script events.
  auto featureEvent = [&](const ScriptEvent& e) {
    if (!shown.scene.single) {
      std::fprintf(stderr,
                   "easel: error: %s: reconstruction and conditions are controls of "
                   "single-volume scenes\n",
                   e.where.c_str());
      return;
    }
    if (e.type == ScriptEvent::Type::Reconstruction) {
      shown.full.reconstruction = *reconstructionFromName(*e.mode);
      if (e.sigma) shown.full.boundaryAware.sigma = *e.sigma;
      reconstruct();
      return;
    }
    const TransferFunction& tf = shown.scene.single->transferFunction;
    SpatialConditions base = tf.conditions;
    if (e.contextOpacity) base.minOpacity = *e.contextOpacity;
    if (e.rampWidth) base.rampWidth = *e.rampWidth;
    if (e.mode) deEmphasisFromName(*e.mode, &base.mode);
    std::string lines;
    for (const std::string& r : e.rules) lines += r + "\n";
    try {
      setConditions(parseConditionLines(lines, tf.labels(), base));
    } catch (const Error& err) {
      files.error = err.what();
      std::fprintf(stderr, "easel: error: %s: %s\n", e.where.c_str(), err.what());
    }
  };
  // The scene panel's script events (volume, mesh).
  auto sceneEvent = [&](const ScriptEvent& e) {
    const bool volume = e.type == ScriptEvent::Type::Volume;
    const std::size_t count = !shown.edits ? 0
                              : volume     ? shown.edits->volumes().size()
                                           : shown.edits->meshes().size();
    if (std::size_t(e.index) >= count) {
      std::fprintf(stderr,
                   "easel: error: %s: the scene has %zu %s%s (scene panels are for fused "
                   "and hybrid scenes)\n",
                   e.where.c_str(), count, volume ? "volume" : "mesh",
                   count == 1 ? ""
                   : volume   ? "s"
                              : "es");
      return;
    }
    if (volume) {
      VolumeEdit& v = shown.edits->volumes()[std::size_t(e.index)];
      if (e.visible) v.visible = *e.visible;
      if (e.weight) v.drawn.weight = *e.weight;
      if (e.translate) v.placement.translate = *e.translate;
      if (e.rotate) v.placement.rotate = *e.rotate;
      shown.edits->place(v);
      if (e.edit) editVolume(shown, e.index);
    } else {
      MeshEdit& m = shown.edits->meshes()[std::size_t(e.index)];
      if (e.visible) m.visible = *e.visible;
      if (e.color) {
        m.colour = glm::dvec3(*e.color);
        m.opacity = e.color->a;
      }
      if (e.translate) m.placement.translate = *e.translate;
      if (e.rotate) m.placement.rotate = *e.rotate;
      shown.edits->place(m);
    }
    sceneEdited();
  };
  auto rebake = [&] {
    try {
      if (applyEditor(shown)) {
        redraw = true;
        if (shown.editor->dragging()) quality.interacting(lastMs);
      }
    } catch (const Error& e) {
      files.error = e.what();
      std::fprintf(stderr, "easel: error: %s\n", e.what());
    }
  };

  while (true) {
    if (glfwWindowShouldClose(win) || quit) {
      if (closeConfirmed || !unsaved()) break;
      glfwSetWindowShouldClose(win, 0);  // ask first
      quit = false;
      if (!pending.active) {
        pending = {true, true, ""};
        std::fprintf(stderr, "easel: unsaved transfer-function changes: asking before closing\n");
      }
    }
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    int ww = 0, wh = 0;
    glfwGetWindowSize(win, &ww, &wh);
    pointer.setWindow(ww, wh, shown.bounds());
    if (fw > 0 && fh > 0 && (fw != shown.full.width || fh != shown.full.height)) {
      shown.full.width = fw;
      shown.full.height = fh;
      redraw = true;
    }
    if (!callbacks.dropped.empty()) {
      open(OpenRequest{callbacks.dropped, ""});
      callbacks.dropped.clear();
    }
    ViewerScene loaded;
    std::string error;
    if (loader.take(loaded, error)) {
      waitLoad = false;
      if (error.empty()) {
        const OpenRequest opened{loaded.input, loaded.series};
        shown = show(std::move(loaded), shown.full.width, shown.full.height);
        ui = std::make_unique<ViewerInteraction>(shown.camera(), shown.bounds());
        callbacks.ui = ui.get();
        pointer.setCamera(ui.get());
        quality = ProgressiveQuality(quality.targetMs());
        redraw = true;
        std::fprintf(stderr, "easel: opened %s\n", opened.label().c_str());
        if (const std::string w = recent.add(opened); !w.empty())
          std::fprintf(stderr, "easel: warning: recent files not saved: %s\n", w.c_str());
      } else if (error != "cancelled") {
        const std::string what = loader.request().label();
        files.error = "Could not open " + what + ":\n" + error;
        std::fprintf(stderr, "easel: error: could not open %s: %s (the current scene is kept)\n",
                     what.c_str(), error.c_str());
      }
    }
    // "idle" holds the script until the ladder is back at full quality, "open" until the load
    // has finished.
    installDerived();
    const bool deriving = shown.derived->busy();
    if (wantIdle && quality.full() && !redraw && !deriving) wantIdle = false;
    const bool holding = (wantIdle && !quality.full()) || waitLoad || loader.busy() || deriving;
    if (const ScriptEvent* e =
            holding ? nullptr : player.step(*ui, pointer, quality, shown.editor.get())) {
      if (e->type == ScriptEvent::Type::Idle) wantIdle = true;
      if (e->type == ScriptEvent::Type::Screenshot) saveScreenshot(e->text);
      if (e->type == ScriptEvent::Type::Open) open(OpenRequest{e->text, e->series});
      if (e->type == ScriptEvent::Type::WindowScreenshot) windowShot = e->text;
      if (e->type == ScriptEvent::Type::Volume || e->type == ScriptEvent::Type::Mesh)
        sceneEvent(*e);
      if (e->type == ScriptEvent::Type::CropBox || e->type == ScriptEvent::Type::ClipPlane)
        clipEvent(*e);
      if (e->type == ScriptEvent::Type::Panel && panel) panel->openSection(e->text);
      if (e->type == ScriptEvent::Type::Conditions || e->type == ScriptEvent::Type::Reconstruction)
        featureEvent(*e);
      if (e->type == ScriptEvent::Type::TfAdd || e->type == ScriptEvent::Type::Tf ||
          e->type == ScriptEvent::Type::Answer)
        editorEvent(*e);
      if (e->type == ScriptEvent::Type::Key) {
        if (e->text == "r")
          ui->reset();
        else
          quit = true;
      }
    }
    rebake();
    const bool interacting =
        ui->takeChanged() || ui->dragging() || pointer.takeBoxChanged() || pointer.grabbed() >= 0;
    if (redraw || interacting) {
      if (interacting && frameNumber > 0) quality.interacting(lastMs);
      render();
      redraw = false;
    } else if (quality.refine()) {
      render();  // idle: one rung finer per frame
    }
    // Image rows are top-first; GL's window origin is bottom-left: flip in the blit (linear
    // where a coarse rung is magnified).
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fw, fh);
    glBlitNamedFramebuffer(fbo, 0, 0, 0, image.width, image.height, 0, fh, fw, 0,
                           GL_COLOR_BUFFER_BIT, image.width == fw ? GL_NEAREST : GL_LINEAR);
    if (panel) {
      files.loading = loader.busy();
      files.fraction = loader.fraction();
      files.stage = loader.stage();
      files.loadingInput = loader.request().label();
      files.deriving = shown.derived->busy() ? shown.derived->what() : std::string();
      files.unsavedPrompt = !pending.active ? ""
                            : pending.close ? "closing the window"
                                            : "opening " + pending.input.label();
      ABufferControls abuffer{&shown.abufferOptions, &shown.abufferStats};
      const Volume* edited = shown.scene.single ? shown.scene.single->volume.get()
                             : shown.editorVolume >= 0
                                 ? shown.edits->volumes()[std::size_t(shown.editorVolume)].data
                                 : nullptr;
      TfEditorControls tf{shown.editor.get(), edited, kNoEditor,
                          shown.scene.editor ? shown.scene.editor->density.get() : nullptr,
                          canSwitchCanvas(shown)};
      SceneControls sceneControls{shown.edits.get(), shown.editorVolume};
      ClipControls clipControls{&shown.full.clipping, shown.bounds(), &cropHandles};
      FeatureControls featureControls{
          &shown.full, shown.scene.single ? &shown.scene.single->transferFunction : nullptr};
      const PanelActions a = panel->draw(
          lastMs, quality, shown.scene.single ? &shown.scene.single->job : nullptr, files,
          ui->camera(), shown.scene.hybrid ? &abuffer : nullptr, &tf,
          shown.edits ? &sceneControls : nullptr, shown.scene.single ? &featureControls : nullptr,
          &clipControls, pointer.grabbed());
      if (a.conditions) setConditions(*a.conditions);
      if (a.reconstructionChanged) reconstruct();
      if (a.editVolume >= 0) editVolume(shown, a.editVolume);
      if (a.tfCanvas) editorCanvas(*a.tfCanvas);
      if (a.sceneChanged) sceneEdited();
      if (!a.tfError.empty()) {
        files.error = a.tfError;
        std::fprintf(stderr, "easel: error: %s\n", a.tfError.c_str());
      }
      if (a.answer) answer(*a.answer, a.answerFile);
      try {
        if (a.saveScreenshot) {
          // The headless path at the chosen size: the same job, full quality.
          RenderSettings& settings = shown.settings();
          const RenderSettings kept = settings;
          settings = shown.full;
          settings.width = a.shotWidth;
          settings.height = a.shotHeight;
          double ms = 0.0;
          const Image shot = shown.draw(&ms);
          settings = kept;
          writeImage(shot, *a.saveScreenshot);
        }
        if (a.saveScene) saveSession(shown, ui->camera(), *a.saveScene);
      } catch (const Error& e) {
        files.error = e.what();  // a target that cannot be written: say so, lose nothing
      }
      if (a.open) open(*a.open);
      if (a.cancelLoad) loader.cancel();
      if (a.cancelDerived) shown.derived->cancel();
      if (a.errorDismissed) files.error.clear();
      if (a.view) ui->view(*a.view);
      if (a.reset) ui->reset();
      if (a.changed || a.active) {
        quality.interacting(lastMs);
        redraw = true;
      }
      rebake();
    }
    if (!windowShot.empty()) {
      writeImage(readWindow(fw, fh), windowShot);
      windowShot.clear();
    }
    glfwSwapBuffers(win);
    if (config.exitAfterFirstFrame && player.done() && quality.full() && !redraw && !wantIdle &&
        !waitLoad && !loader.busy() && !shown.derived->busy())
      break;
    if (!player.done() || redraw || !quality.full() || loader.busy())
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.05);
  }
  if (!config.screenshot.empty()) saveScreenshot(config.screenshot);
  if (!config.saveScene.empty()) saveSession(shown, ui->camera(), config.saveScene);
  glDeleteFramebuffers(1, &fbo);
}

}  // namespace easel
