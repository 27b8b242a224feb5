#include "app/viewer/shown_scene.h"

#include <filesystem>

#include "app/viewer/tf_convert.h"
#include "app/viewer/tf_density.h"
#include "app/viewer/tf_editor_2d.h"
#include "data/error.h"
#include "tf/tf_file.h"

namespace easel {

const char kNoEditor[] =
    "the transfer-function editor edits the 1D and 2D functions of single-volume scenes (without "
    "vessel shifts) and the 1D functions of fused and hybrid scenes; this scene has none to "
    "edit";

// The scene panel's edits of a fused or hybrid scene as loaded, and an editor for each volume
// whose function is 1D (the first such one is edited).
static void startSceneEdits(Shown& s) {
  FusedFrame& frame = s.scene.hybrid ? s.scene.hybrid->loaded : *s.scene.fused;
  FusedJob loaded = s.scene.hybrid ? s.scene.hybrid->job.fused : frame.job;
  std::vector<double> opacities;
  if (s.scene.hybrid) {
    loaded.meshes.clear();
    for (const TranslucentMesh& m : s.scene.hybrid->job.meshes) {
      loaded.meshes.push_back({m.mesh, glm::dvec3(m.colour), m.name});
      opacities.push_back(m.colour.a);
    }
  }
  std::vector<Volume*> volumes;
  for (const auto& v : frame.volumes) volumes.push_back(v.get());
  s.edits = std::make_unique<SceneEdits>(frame.scene, loaded, volumes, opacities);
  s.applied = *s.edits;
  for (const VolumeEdit& v : s.edits->volumes()) {
    std::unique_ptr<TfEditor> editor;
    if (!v.drawn.tf.is2D()) {
      const ValueRange r = v.data->valueRange();
      editor = std::make_unique<TfEditor>(v.drawn.tf, glm::dvec2(r.min, r.max));
    }
    s.parked.push_back(std::move(editor));
  }
  for (std::size_t i = 0; i < s.parked.size(); ++i)
    if (s.parked[i]) {
      s.editor = std::move(s.parked[i]);
      s.editorVolume = int(i);
      break;
    }
}

// Shows volume i's function in the editor (the current one is parked with its undo history).
void editVolume(Shown& s, int i) {
  if (!s.edits || i == s.editorVolume || i < 0 || i >= int(s.parked.size()) || !s.parked[i]) return;
  if (s.editorVolume >= 0) s.parked[std::size_t(s.editorVolume)] = std::move(s.editor);
  s.editor = std::move(s.parked[std::size_t(i)]);
  s.editorVolume = i;
  s.bakedRevision = s.editor->revision();  // its edits were applied while it was shown
}

// applySceneEdits without the bounds: the edits into the job of whichever frame draws them
// (the frame changes kind when its meshes become translucent or all opaque again).
static void applyEditsToFrame(Shown& s) {
  const SceneEdits& edits = *s.edits;
  if (edits.translucent() && s.scene.fused) {
    auto h = std::make_unique<HybridFrame>();
    h->loaded = std::move(*s.scene.fused);
    h->job.fused = h->loaded.job;
    edits.apply(h->job);
    h->job.checkSupported();
    s.scene.hybrid = std::move(h);
    s.scene.fused.reset();
    s.fusedRaycaster.reset();
    s.abuffer = std::make_unique<ABufferRenderer>();
    return;
  }
  if (!edits.translucent() && s.scene.hybrid) {
    FusedJob job = s.scene.hybrid->job.fused;
    edits.apply(job);
    job.checkSupported();
    auto f = std::make_unique<FusedFrame>(std::move(s.scene.hybrid->loaded));
    f->job = std::move(job);
    s.scene.fused = std::move(f);
    s.scene.hybrid.reset();
    s.abuffer.reset();
    s.fusedRaycaster = std::make_unique<FusedRaycaster>();
    return;
  }
  if (s.scene.hybrid) {
    HybridJob job = s.scene.hybrid->job;
    edits.apply(job);
    job.checkSupported();
    s.scene.hybrid->job = std::move(job);
  } else {
    FusedJob job = s.scene.fused->job;
    edits.apply(job);
    job.checkSupported();
    s.scene.fused->job = std::move(job);
  }
}

void applySceneEdits(Shown& s) {
  applyEditsToFrame(s);
  s.updateBounds();  // moved volumes and meshes move them
}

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
  if (Frame* f = s.scene.single.get(); f && !f->job.vesselShift.field) {
    const ValueRange r = f->volume->valueRange();
    if (f->transferFunction.is2D())
      s.editor = std::make_unique<TfEditor2D>(
          f->transferFunction,
          s.scene.editor ? s.scene.editor->canvas : canvasFor(*f->volume, f->transferFunction));
    else
      s.editor = std::make_unique<TfEditor>(f->transferFunction, glm::dvec2(r.min, r.max));
  }
  if (!s.scene.single) startSceneEdits(s);
  s.updateBounds();
  return s;
}

// Whether drawing `tf` with this reconstruction needs meta-data derived from the whole volume.
bool needsDerived(const TransferFunction& tf, Reconstruction r) {
  return !tf.conditions.empty() || r == Reconstruction::BoundaryAware;
}

// Starts deriving for `tf` (false while a derivation runs: the caller asks again later).
bool startDerived(Shown& s, TransferFunction tf, Reconstruction r, std::uint64_t tag) {
  Frame& f = *s.scene.single;
  return s.derived->start(*f.volume, {std::move(tf), r, s.full.tfTableSize, f.scene.path, tag},
                          f.nmdCache);
}

// Rebakes the frame's table when the editor's function changed; true then. An edit the frame
// cannot draw (its spatial conditions name a label no widget has any more) is undone and
// reported (easel::Error).
bool applyEditor(Shown& shown) {
  if (!shown.editor || shown.editor->revision() == shown.bakedRevision) return false;
  if (shown.edits) {  // a fused or hybrid scene: the edited volume's function
    VolumeEdit& v = shown.edits->volumes().at(std::size_t(shown.editorVolume));
    const FusedVolume kept = v.drawn;
    try {
      v.drawn.tf = shown.editor->tf();
      v.drawn.opacityUnitDistance = v.drawn.tf.opacityUnitDistance;
      v.drawn.lut = v.drawn.tf.bake(shown.full.tfTableSize);
      applySceneEdits(shown);
    } catch (const Error& e) {
      v.drawn = kept;
      shown.editor->endDrag();
      shown.editor->undo();
      shown.bakedRevision = shown.editor->revision();
      applySceneEdits(shown);
      throw Error(std::string("the transfer-function edit was undone: ") + e.what());
    }
    shown.bakedRevision = shown.editor->revision();
    return true;
  }
  Frame& f = *shown.scene.single;
  if (needsDerived(shown.editor->tf(), shown.full.reconstruction)) {
    // Off the render thread; the frame keeps its function until installDerived. While one
    // derivation runs this is asked again each frame, and the latest edit goes next.
    startDerived(shown, shown.editor->tf(), shown.full.reconstruction, shown.editor->revision());
    return false;
  }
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
    if ((shown.editor && shown.editor->revision() != 0) || shown.conditionsEdited ||
        shown.canvasSwitched) {
      const bool sceneTf = session.transferFunctions.count(entry.transferFunction) > 0;
      const std::string name = sceneTf ? entry.transferFunction : std::string("edited");
      session.transferFunctions[name] =
          inlineSpec(shown.editor ? shown.editor->tf() : f->transferFunction);
      entry.transferFunction = name;
    }
  }
  if (shown.edits) {
    shown.edits->writeTo(session);
    // Each edited function goes into the scene under a name of its own: volumes may share one.
    for (std::size_t i = 0; i < shown.edits->volumes().size(); ++i) {
      const TfEditor* editor =
          int(i) == shown.editorVolume ? shown.editor.get() : shown.parked[i].get();
      if (!editor || editor->revision() == 0) continue;
      const int entry = shown.edits->volumes()[i].entry;
      const std::string name = "edited-volume-" + std::to_string(entry);
      session.transferFunctions[name] = inlineSpec(editor->tf());
      session.volumes.at(std::size_t(entry)).transferFunction = name;
    }
  }
  saveScene(session, path);
}

// Saves the shown editor's function to `file` and every other unsaved one beside it
// (FILE-volume-N.json, N the volume's scene entry); returns the files written.
std::string saveEditors(Shown& s, const std::string& file) {
  std::string written;
  // `editor` to FILE with `suffix` before its extension, listed in what was written.
  auto saveBeside = [&](TfEditor& editor, const std::string& suffix) {
    const std::filesystem::path f = file;
    const std::filesystem::path to =
        f.parent_path() / (f.stem().string() + suffix + f.extension().string());
    editor.save(to);
    written += (written.empty() ? "" : ", ") + to.string();
  };
  if (s.editor && (s.editor->dirty() || !s.edits)) saveBeside(*s.editor, "");
  for (std::size_t i = 0; i < s.parked.size(); ++i)
    if (s.parked[i] && s.parked[i]->dirty())
      saveBeside(*s.parked[i], "-volume-" + std::to_string(s.edits->volumes()[i].entry));
  if (s.otherCanvas && s.otherCanvas->dirty())  // the other canvas' function
    saveBeside(*s.otherCanvas, s.otherCanvas->tf().is2D() ? "-2d" : "-1d");
  return written;
}

bool canSwitchCanvas(const Shown& s) {
  const Frame* f = s.scene.single.get();
  return f && s.editor && f->volume->components() == 1 && !f->job.vesselShift.field &&
         (!s.editor->tf().is2D() || s.editor->tf().axes() == WidgetAxes::ValueGradient);
}

void switchCanvas(Shown& s, WidgetAxes axes) {
  if (!canSwitchCanvas(s))
    throw Error(
        "this scene's editor keeps its canvas (a two-channel volume, vessel shifts, or a "
        "fused scene)");
  const WidgetAxes now = s.editor->tf().axes();
  if (axes == now) return;
  if (s.otherCanvas && s.otherCanvas->tf().axes() == axes) {
    std::swap(s.editor, s.otherCanvas);
  } else {
    const Volume& v = *s.scene.single->volume;
    const ValueRange r = v.valueRange();
    std::unique_ptr<TfEditor> next;
    if (axes == WidgetAxes::ValueGradient) {
      auto density =
          std::make_shared<const TfDensityImage>(tfDensity(v, WidgetAxes::ValueGradient));
      const TransferFunction tf =
          toValueGradient(s.editor->tf(), {r.min, r.max}, std::max(density->maxGradient, 1e-6));
      s.scene.editor = editorData(v, tf, std::move(density));
      next = std::make_unique<TfEditor2D>(tf, s.scene.editor->canvas);
    } else {
      next = std::make_unique<TfEditor>(toValue(s.editor->tf()), glm::dvec2(r.min, r.max));
    }
    next->markUnsaved();
    s.otherCanvas = std::move(s.editor);
    s.editor = std::move(next);
  }
  s.canvasSwitched = true;
  s.bakedRevision = ~std::uint64_t{0};  // whatever its revision, the frame draws it next
}

}  // namespace easel
