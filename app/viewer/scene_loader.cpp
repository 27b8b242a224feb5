#include "app/viewer/scene_loader.h"

#include <chrono>

#include "app/viewer/dicom_access.h"

namespace easel {

void prepareEditorData(ViewerScene& scene) {
  const Frame* f = scene.single.get();
  if (f && f->transferFunction.is2D() && !f->job.vesselShift.field)
    scene.editor = editorData(*f->volume, f->transferFunction);
}

SceneLoader::~SceneLoader() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool SceneLoader::start(const OpenRequest& request) {
  if (busy_) return false;
  if (worker_.joinable()) worker_.join();
  busy_ = true;
  done_ = false;
  cancel_ = false;
  fraction_ = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    request_ = request;
    stage_ = "opening";
    error_.clear();
  }
  worker_ = std::thread([this, request] {
    Progress progress;
    progress.cancel = &cancel_;
    progress.report = [this](double f, const std::string& stage) {
      fraction_ = f;
      std::lock_guard<std::mutex> lock(mutex_);
      stage_ = stage;
    };
    ViewerScene scene;
    std::string error;
    try {
      // An abandoned series scan may still be reading a DICOM folder: wait for it.
      std::unique_lock<std::timed_mutex> dicom(dicomAccess(), std::defer_lock);
      while (!dicom.try_lock_for(std::chrono::milliseconds(50))) {
        progress(0.0, "waiting for a DICOM folder scan to finish");
        progress.checkCancel();
      }
      scene = load_(request, progress);
      progress.checkCancel();
      progress(1.0, "counting the histogram the transfer-function editor shows");
      prepareEditorData(scene);
    } catch (const Cancelled&) {
      error = "cancelled";
    } catch (const std::exception& e) {
      error = e.what();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(scene);
      error_ = error;
    }
    done_ = true;
    busy_ = false;
  });
  return true;
}

std::string SceneLoader::stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

OpenRequest SceneLoader::request() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return request_;
}

bool SceneLoader::take(ViewerScene& scene, std::string& error) {
  if (!done_) return false;
  if (worker_.joinable()) worker_.join();
  done_ = false;
  std::lock_guard<std::mutex> lock(mutex_);
  scene = std::move(result_);
  result_ = ViewerScene();
  error = error_;
  return true;
}

}  // namespace easel
