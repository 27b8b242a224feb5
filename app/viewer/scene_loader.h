#pragma once
// Opening a study or scene off the render thread (issue 9, parts 1 and 6): loading, and the
// preprocessing it implies (NMD, vessel shifts, atlas registration), runs on a worker thread
// with its progress readable and a cancel flag, while the window keeps drawing the current
// scene. A failure leaves the current scene as it was and reports its message.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/viewer/open_request.h"
#include "app/viewer/tf_density.h"
#include "classify/progress.h"
#include "fusion/abuffer/hybrid_frame.h"
#include "fusion/render/fused_frame.h"
#include "renderer/frame_setup.h"

namespace easel {

// What the window draws: the single-volume frame, the fused one, or the hybrid one (translucent
// meshes, through the A-buffer). Exactly one is set.
struct ViewerScene {
  std::string input;
  std::string series;  // the OpenRequest's
  std::unique_ptr<Frame> single;
  std::unique_ptr<FusedFrame> fused;
  std::unique_ptr<HybridFrame> hybrid;
  // A single volume's 2D function: what its editor needs (prepareEditorData).
  std::optional<EditorData> editor;
};

// Derives what the scene's 2D editor needs (a pass over the volume), where it has one.
void prepareEditorData(ViewerScene& scene);

using SceneLoadFunction = std::function<ViewerScene(const OpenRequest&, const Progress&)>;

class SceneLoader {
 public:
  explicit SceneLoader(SceneLoadFunction load) : load_(std::move(load)) {}
  ~SceneLoader();
  SceneLoader(const SceneLoader&) = delete;
  SceneLoader& operator=(const SceneLoader&) = delete;

  // Starts loading `request` (ignored while a load runs: false).
  bool start(const OpenRequest& request);
  bool busy() const { return busy_.load(); }
  void cancel() { cancel_ = true; }
  // Progress of the running load.
  double fraction() const { return fraction_.load(); }
  std::string stage() const;
  OpenRequest request() const;  // the running (or last) load's

  // Once a load has finished: true, with the scene in `scene` or the reason in `error`
  // ("cancelled" when cancelled).
  bool take(ViewerScene& scene, std::string& error);

 private:
  SceneLoadFunction load_;
  std::thread worker_;
  std::atomic<bool> busy_{false}, done_{false}, cancel_{false};
  std::atomic<double> fraction_{0.0};
  mutable std::mutex mutex_;
  std::string stage_, error_;
  OpenRequest request_;
  ViewerScene result_;
};

}  // namespace easel
