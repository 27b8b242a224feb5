#include "app/viewer/viewer_window.h"

#include "renderer/gl/gl.h"  // before GLFW, which must not pull in a system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "app/viewer/event_script.h"
#include "app/viewer/interaction.h"
#include "app/viewer/progressive_quality.h"
#include "app/viewer/recent_files.h"
#include "app/viewer/tf_editor.h"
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

const char kNoEditor[] =
    "the transfer-function editor edits 1D functions of single-volume scenes (without vessel "
    "shifts); this scene has none to edit";

// Replays a script one event per frame (a drag one step per frame, a widget drag too), so each
// event is drawn as a user's input would be.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptEvent> events) : events_(std::move(events)) {}
  bool done() const { return next_ >= events_.size(); }
  // Applies the next step; returns the events the loop handles itself (idle, screenshot, key,
  // open, the editor's other events, answer), or null. `editor` is null where the scene has
  // none.
  const ScriptEvent* step(ViewerInteraction& ui, ProgressiveQuality& quality, TfEditor* editor) {
    if (done()) return nullptr;
    const ScriptEvent& e = events_[next_];
    switch (e.type) {
      case ScriptEvent::Type::TfDrag: {
        if (!editor) {
          std::fprintf(stderr, "easel: error: %s: tf_drag: %s\n", e.where.c_str(), kNoEditor);
          break;
        }
        try {
          if (dragStep_ == 0) editor->beginDrag();
          ++dragStep_;
          if (e.handle == "body")
            editor->move(e.widget, e.to.x / e.steps, e.to.y / e.steps);
          else
            editor->resize(e.widget, e.handle == "left" ? TfHandle::LeftEdge : TfHandle::RightEdge,
                           e.to.x / e.steps);
          if (dragStep_ < e.steps) return nullptr;
        } catch (const Error& err) {
          std::fprintf(stderr, "easel: error: %s: tf_drag: %s\n", e.where.c_str(), err.what());
        }
        editor->endDrag();
        dragStep_ = 0;
        break;
      }
      case ScriptEvent::Type::Drag: {
        if (dragStep_ == 0) ui.press(e.from.x, e.from.y);
        ++dragStep_;
        const double t = double(dragStep_) / e.steps;
        ui.move(e.from.x + t * (e.to.x - e.from.x), e.from.y + t * (e.to.y - e.from.y));
        if (dragStep_ < e.steps) return nullptr;
        ui.release();
        dragStep_ = 0;
        break;
      }
      case ScriptEvent::Type::Scroll:
        ui.scroll(e.value);
        break;
      case ScriptEvent::Type::View:
        ui.view(*standardViewFromName(e.text));
        break;
      case ScriptEvent::Type::TargetMs:
        quality.setTargetMs(e.value);
        break;
      case ScriptEvent::Type::Wait:
        std::this_thread::sleep_for(std::chrono::duration<double>(e.value));
        break;
      default:
        ++next_;
        return &e;
    }
    ++next_;
    return nullptr;
  }

 private:
  std::vector<ScriptEvent> events_;
  std::size_t next_ = 0;
  int dragStep_ = 0;
};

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
  RenderSettings& settings() {
    if (scene.hybrid) return scene.hybrid->job.fused.settings;
    return scene.fused ? scene.fused->job.settings : scene.single->job.settings;
  }
  Camera& camera() {
    if (scene.hybrid) return scene.hybrid->job.fused.camera;
    return scene.fused ? scene.fused->job.camera : scene.single->job.camera;
  }
  Bounds bounds() const {
    if (scene.hybrid) return fusedWorldBounds(scene.hybrid->loaded.job);
    return scene.fused ? fusedWorldBounds(scene.fused->job) : scene.single->volume->worldBounds();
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
};

Shown show(ViewerScene scene, int width, int height) {
  Shown s;
  s.scene = std::move(scene);
  if (s.scene.hybrid)
    s.abuffer = std::make_unique<ABufferRenderer>();
  else if (s.scene.fused)
    s.fusedRaycaster = std::make_unique<FusedRaycaster>();
  else
    s.raycaster = std::make_unique<GpuRaycaster>();
  s.full = s.settings();
  s.full.width = width;
  s.full.height = height;
  if (Frame* f = s.scene.single.get();
      f && !f->transferFunction.is2D() && !f->job.vesselShift.field) {
    const ValueRange r = f->volume->valueRange();
    s.editor = std::make_unique<TfEditor>(f->transferFunction, glm::dvec2(r.min, r.max));
  }
  return s;
}

// Rebakes the frame's table when the editor's function changed; true then. An edit the frame
// cannot draw (its spatial conditions name a label no widget has any more) is undone and
// reported (easel::Error).
bool applyEditor(Shown& shown) {
  if (!shown.editor || shown.editor->revision() == shown.bakedRevision) return false;
  Frame& f = *shown.scene.single;
  auto apply = [&] {
    f.transferFunction = shown.editor->tf();
    setTransferFunction(f.job, f.transferFunction);
    updateConditions(f);
    f.job.checkSupported();
    shown.bakedRevision = shown.editor->revision();
  };
  try {
    apply();
  } catch (const Error& e) {
    const std::string what = e.what();
    shown.editor->endDrag();
    shown.editor->undo();
    apply();
    throw Error("the transfer-function edit was undone: " + what);
  }
  return true;
}

// The session as a scene `easel render` reproduces: the scene with the window's camera, full
// settings and the panel's control values.
void saveSession(const Shown& shown, const Camera& camera, const std::string& path) {
  Scene session = shown.source();
  session.camera = camera;
  session.render = shown.full;
  if (const Frame* f = shown.scene.single.get()) {
    VolumeEntry& entry = session.volumes.at(std::size_t(f->entry));
    if (entry.atlas.enabled) entry.atlas.deEmphasis = f->job.roi.deEmphasis;
    if (entry.vesselShift.enabled) entry.vesselShift.strength = f->job.vesselShift.strength;
    // An edited function goes into the scene itself (a saved TF file may change later).
    if (shown.editor && shown.editor->revision() != 0) {
      const bool sceneTf = session.transferFunctions.count(entry.transferFunction) > 0;
      const std::string name = sceneTf ? entry.transferFunction : std::string("edited");
      session.transferFunctions[name] = inlineSpec(shown.editor->tf());
      entry.transferFunction = name;
    }
  }
  saveScene(session, path);
}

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
    if (action == GLFW_PRESS && !(c->panel && c->panel->wantsMouse())) c->ui->press(x, y);
    if (action == GLFW_RELEASE) c->ui->release();
  });
  glfwSetCursorPosCallback(win, [](GLFWwindow* w, double x, double y) {
    static_cast<Callbacks*>(glfwGetWindowUserPointer(w))->ui->move(x, y);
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
  ViewerScene first = config.load(config.input, Progress{});
  const RenderSettings& s0 = first.hybrid  ? first.hybrid->job.fused.settings
                             : first.fused ? first.fused->job.settings
                                           : first.single->job.settings;
  auto ctx = gl::createWindowContext(s0.width, s0.height, "Easel - " + config.input, true);
  GLFWwindow* win = ctx->window();
  Shown shown = show(std::move(first), s0.width, s0.height);

  auto ui = std::make_unique<ViewerInteraction>(shown.camera(), shown.bounds());
  Callbacks callbacks;
  callbacks.ui = ui.get();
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
    std::snprintf(title, sizeof title, "Easel - %s - %.0f ms (%s)", shown.scene.input.c_str(),
                  lastMs, quality.current().name().c_str());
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
  auto startOpen = [&](const std::string& input) {
    if (loader.start(input)) waitLoad = true;
  };
  // What the unsaved-changes prompt holds back until it is answered: opening `input`, or
  // closing the window. Nothing is discarded without an answer.
  struct Pending {
    bool active = false, close = false;
    std::string input;
  } pending;
  bool closeConfirmed = false;
  // Without a panel only a script still running can answer: otherwise nobody could.
  auto unsaved = [&] {
    if (!shown.editor || !shown.editor->dirty()) return false;
    if (panel || !player.done()) return true;
    std::fprintf(stderr,
                 "easel: unsaved transfer-function changes: discarded (no panel to ask in)\n");
    return false;
  };
  auto open = [&](const std::string& input) {
    if (!waitLoad && !loader.busy() && unsaved()) {
      if (pending.active) return;  // one question at a time
      pending = {true, false, input};
      std::fprintf(stderr, "easel: unsaved transfer-function changes: asking before opening %s\n",
                   input.c_str());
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
    const std::string what = p.close ? "closing the window" : "opening " + p.input;
    if (button == "cancel") {
      std::fprintf(stderr, "easel: unsaved transfer-function changes: kept (%s cancelled)\n",
                   what.c_str());
      return;
    }
    if (button == "save") {
      if (file.empty()) file = shown.editor->lastFile();
      try {
        if (file.empty()) throw Error("no file to save the transfer function to");
        shown.editor->save(file);
        std::fprintf(stderr, "easel: unsaved transfer-function changes: saved to %s\n",
                     file.c_str());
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
  // The editor's script events other than drags (tf_add, tf, answer).
  auto editorEvent = [&](const ScriptEvent& e) {
    if (e.type == ScriptEvent::Type::Answer) return answer(e.text, e.file);
    if (!shown.editor) {
      std::fprintf(stderr, "easel: error: %s: %s\n", e.where.c_str(), kNoEditor);
      return;
    }
    TfEditor& ed = *shown.editor;
    try {
      if (e.type == ScriptEvent::Type::TfAdd) {
        WidgetShape shape = WidgetShape::Gaussian;
        shapeFromName(e.text, &shape);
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
      }
    } catch (const Error& err) {
      files.error = err.what();
      std::fprintf(stderr, "easel: error: %s: %s\n", e.where.c_str(), err.what());
    }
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
    if (fw > 0 && fh > 0 && (fw != shown.full.width || fh != shown.full.height)) {
      shown.full.width = fw;
      shown.full.height = fh;
      redraw = true;
    }
    if (!callbacks.dropped.empty()) {
      open(callbacks.dropped);
      callbacks.dropped.clear();
    }
    ViewerScene loaded;
    std::string error;
    if (loader.take(loaded, error)) {
      waitLoad = false;
      if (error.empty()) {
        const std::string input = loaded.input;
        shown = show(std::move(loaded), shown.full.width, shown.full.height);
        ui = std::make_unique<ViewerInteraction>(shown.camera(), shown.bounds());
        callbacks.ui = ui.get();
        quality = ProgressiveQuality(quality.targetMs());
        redraw = true;
        if (const std::string w = recent.add(input); !w.empty())
          std::fprintf(stderr, "easel: warning: recent files not saved: %s\n", w.c_str());
      } else if (error != "cancelled") {
        files.error = "Could not open " + loader.input() + ":\n" + error;
        std::fprintf(stderr, "easel: error: could not open %s: %s (the current scene is kept)\n",
                     loader.input().c_str(), error.c_str());
      }
    }
    // "idle" holds the script until the ladder is back at full quality, "open" until the load
    // has finished.
    if (wantIdle && quality.full() && !redraw) wantIdle = false;
    const bool holding = (wantIdle && !quality.full()) || waitLoad || loader.busy();
    if (const ScriptEvent* e = holding ? nullptr : player.step(*ui, quality, shown.editor.get())) {
      if (e->type == ScriptEvent::Type::Idle) wantIdle = true;
      if (e->type == ScriptEvent::Type::Screenshot) saveScreenshot(e->text);
      if (e->type == ScriptEvent::Type::Open) open(e->text);
      if (e->type == ScriptEvent::Type::WindowScreenshot) windowShot = e->text;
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
    const bool interacting = ui->takeChanged() || ui->dragging();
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
      files.loadingInput = loader.input();
      files.unsavedPrompt = !pending.active ? ""
                            : pending.close ? "closing the window"
                                            : "opening " + pending.input;
      ABufferControls abuffer{&shown.abufferOptions, &shown.abufferStats};
      TfEditorControls tf{shown.editor.get(),
                          shown.scene.single ? shown.scene.single->volume.get() : nullptr,
                          kNoEditor};
      const PanelActions a =
          panel->draw(lastMs, quality, shown.scene.single ? &shown.scene.single->job : nullptr,
                      files, ui->camera(), shown.scene.hybrid ? &abuffer : nullptr, &tf);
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
        !waitLoad && !loader.busy())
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
