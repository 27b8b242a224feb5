// easel view [INPUT]: a minimal interactive window (GLFW) over the same raycaster the headless
// path uses. Left drag orbits, scroll zooms, R resets, Esc quits. The full viewer (TF editor,
// panels, progressive refinement) is its own piece of work.
#include <CLI/CLI.hpp>

#include "renderer/gl/gl.h"  // before GLFW, which must not pull in a system GL header
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "app/commands.h"
#include "app/condition_options.h"
#include "app/options.h"
#include "app/vessel_options.h"
#include "data/io/load_volume.h"
#include "fusion/render/fused_frame.h"
#include "fusion/render/fused_raycaster.h"
#include "renderer/frame_setup.h"
#include "renderer/gl/context.h"
#include "renderer/raycast/gpu_raycaster.h"

namespace easel::app {

namespace {

struct ViewOptions {
  std::string input = "phantom:torso";
  std::string screenshot;
  bool exitAfterFirstFrame = false;
  CommonRenderOptions common;
  ConditionOptions conditions;
  VesselOptions vessels;
};

// Rotates the eye about the target: yaw about the camera's up axis, pitch about its right axis.
void orbit(Camera& cam, double yaw, double pitch) {
  const CameraBasis b = cameraBasis(cam);
  glm::dvec3 offset = cam.eye - cam.target;
  const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), pitch, b.right) *
                       glm::rotate(glm::dmat4(1.0), yaw, b.up);
  offset = glm::dvec3(r * glm::dvec4(offset, 0.0));
  cam.eye = cam.target + offset;
  cam.up = glm::dvec3(r * glm::dvec4(b.up, 0.0));
}

struct Interaction {
  Camera camera, home;
  bool dragging = false;
  double lastX = 0, lastY = 0;
  bool dirty = true;
};

void run(const ViewOptions& o) {
  Scene scene = sceneForInput(o.input);
  applyTransferFunctionFile(o.common, scene);
  applyChannelOptions(o.common, scene);
  applyCommonOptions(o.common, scene.render);
  applyVesselOptions(o.vessels, scene);
  if (o.common.size.empty()) scene.render.width = scene.render.height = 512;
  refuseConditionOptionsForFusion(o.conditions, scene);
  // What the window draws, behind one call: the single-volume raycaster, or the fused one for
  // scenes with several visible volumes or meshes.
  std::unique_ptr<Frame> single;
  std::unique_ptr<FusedFrame> fused;
  if (needsFusion(scene)) fused = std::make_unique<FusedFrame>(prepareFusedFrame(scene));
  else
    single = std::make_unique<Frame>(prepareFrame(
        scene, [&](TransferFunction& tf) { applyConditionOptions(o.conditions, tf); },
        stderrProgress()));
  RenderSettings& settings = fused ? fused->job.settings : single->job.settings;
  Camera& camera = fused ? fused->job.camera : single->job.camera;
  auto ctx = gl::createWindowContext(settings.width, settings.height, "Easel - " + o.input, true);
  GLFWwindow* win = ctx->window();
  std::unique_ptr<GpuRaycaster> raycaster;
  std::unique_ptr<FusedRaycaster> fusedRaycaster;
  if (fused) fusedRaycaster = std::make_unique<FusedRaycaster>();
  else raycaster = std::make_unique<GpuRaycaster>();
  auto draw = [&](double* ms) {
    if (fused) {
      FusedStats stats;
      Image img = fusedRaycaster->render(fused->job, &stats);
      *ms = stats.dispatchMilliseconds;
      return img;
    }
    RaycastStats stats;
    Image img = raycaster->render(single->job, &stats);
    *ms = stats.dispatchMilliseconds;
    return img;
  };

  Interaction ui;
  ui.camera = ui.home = camera;
  glfwSetWindowUserPointer(win, &ui);
  glfwSetMouseButtonCallback(win, [](GLFWwindow* w, int button, int action, int) {
    auto* s = static_cast<Interaction*>(glfwGetWindowUserPointer(w));
    if (button == GLFW_MOUSE_BUTTON_LEFT) s->dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &s->lastX, &s->lastY);
  });
  glfwSetCursorPosCallback(win, [](GLFWwindow* w, double x, double y) {
    auto* s = static_cast<Interaction*>(glfwGetWindowUserPointer(w));
    if (!s->dragging) return;
    orbit(s->camera, -(x - s->lastX) * 0.01, -(y - s->lastY) * 0.01);
    s->lastX = x;
    s->lastY = y;
    s->dirty = true;
  });
  glfwSetScrollCallback(win, [](GLFWwindow* w, double, double dy) {
    auto* s = static_cast<Interaction*>(glfwGetWindowUserPointer(w));
    s->camera.eye = s->camera.target + (s->camera.eye - s->camera.target) * std::pow(0.9, dy);
    s->camera.orthoHeight *= std::pow(0.9, dy);
    s->dirty = true;
  });
  glfwSetKeyCallback(win, [](GLFWwindow* w, int key, int, int action, int) {
    auto* s = static_cast<Interaction*>(glfwGetWindowUserPointer(w));
    if (action != GLFW_PRESS) return;
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_Q) glfwSetWindowShouldClose(w, 1);
    if (key == GLFW_KEY_R) {
      s->camera = s->home;
      s->dirty = true;
    }
  });

  // The frame is drawn into a texture and blitted to the window through a framebuffer.
  gl::Texture shown;
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  Image image;
  while (!glfwWindowShouldClose(win)) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    if (fw > 0 && fh > 0 && (fw != settings.width || fh != settings.height)) {
      settings.width = fw;
      settings.height = fh;
      ui.dirty = true;
    }
    if (ui.dirty) {
      camera = ui.camera;
      double ms = 0.0;
      image = draw(&ms);
      shown = gl::Texture::create2D(GL_RGBA32F, image.width, image.height,
                                    image.rgba.size() * 16, "viewer display image");
      glTextureSubImage2D(shown.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT,
                          image.rgba.data());
      glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, shown.id(), 0);
      char title[256];
      std::snprintf(title, sizeof title, "Easel - %s - %.0f ms", o.input.c_str(),
                    ms);
      glfwSetWindowTitle(win, title);
      ui.dirty = false;
    }
    // Image rows are top-first; GL's window origin is bottom-left: flip in the blit.
    glBlitNamedFramebuffer(fbo, 0, 0, 0, image.width, image.height, 0, fh, fw, 0,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glfwSwapBuffers(win);
    if (!o.screenshot.empty() && o.exitAfterFirstFrame) {
      writeImage(image, o.screenshot);
      break;
    }
    glfwWaitEventsTimeout(0.05);
  }
  if (!o.screenshot.empty() && !o.exitAfterFirstFrame) writeImage(image, o.screenshot);
  glDeleteFramebuffers(1, &fbo);
}

}  // namespace

void addViewCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand("view", "Open an interactive window");
  cmd->add_option("input", o->input, "Scene, study or phantom:NAME (default phantom:torso)");
  cmd->add_option("--screenshot", o->screenshot, "Save the last frame shown to this PNG");
  cmd->add_flag("--exit", o->exitAfterFirstFrame, "Exit after the first frame (with --screenshot)");
  addCommonRenderOptions(*cmd, o->common);
  addConditionOptions(*cmd, o->conditions);
  addVesselOptions(*cmd, o->vessels);
  cmd->callback([o, &exitCode] {
    run(*o);
    exitCode = 0;
  });
}

}  // namespace easel::app
