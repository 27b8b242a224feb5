#pragma once
// Anatomical regions of interest from a registered atlas (docs/atlas-roi.md), as a scene's
// volume entry gives them under "atlas": the atlas (an intensity template and label volumes on
// its grid), how it is registered to the entry's volume, which regions are of interest, and
// how everything else is de-emphasised by its distance to them. Plain data with its checks, so
// the scene layer can read, validate and write it without linking the registration.
#include <optional>
#include <string>
#include <vector>

#include "data/deemphasis.h"

namespace easel {

enum class RegistrationMethod { Demons, Morphons };
const char* registrationMethodName(RegistrationMethod m);  // "demons", "morphons"
std::optional<RegistrationMethod> registrationMethodFromName(const std::string& name);

// One label volume of the atlas, on the template's grid. `key` qualifies region names when an
// atlas has several (Julich-Brain: one per hemisphere, the same names in each).
struct AtlasLabelFile {
  std::string file;
  std::string key;  // default: the file's stem
  bool operator==(const AtlasLabelFile&) const = default;
};

struct AtlasRoiSettings {
  bool enabled = false;
  std::string templateFile;            // the atlas image that is registered (moving)
  std::vector<AtlasLabelFile> labels;  // at least one
  std::string names;  // optional label names: a JSON file with "labels": [name of 0, of 1, ...]
  // The regions of interest: a label number or name, optionally "key:number" / "key:name" to
  // pick one label file (unqualified: every label file). At least one; several combine.
  std::vector<std::string> regions;
  RegistrationMethod method = RegistrationMethod::Morphons;
  bool affine = true;
  int levels = 0;         // 0: the registration's default
  int iterations = 0;     // per level; 0: the method's default
  std::string transform;  // a field written by `easel register`; empty: registered on load
  bool cache = true;      // registrations are cached on disk (classify/registration)
  DistanceDeEmphasis deEmphasis;

  std::string problem() const;
  void validate(const std::string& where) const;
  bool operator==(const AtlasRoiSettings&) const = default;
};

}  // namespace easel
