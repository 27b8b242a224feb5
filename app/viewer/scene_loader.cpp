#include "app/viewer/scene_loader.h"

namespace easel {

SceneLoader::~SceneLoader() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

bool SceneLoader::start(const std::string& input) {
  if (busy_) return false;
  if (worker_.joinable()) worker_.join();
  busy_ = true;
  done_ = false;
  cancel_ = false;
  fraction_ = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    input_ = input;
    stage_ = "opening";
    error_.clear();
  }
  worker_ = std::thread([this, input] {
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
      scene = load_(input, progress);
      progress.checkCancel();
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

std::string SceneLoader::input() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return input_;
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
