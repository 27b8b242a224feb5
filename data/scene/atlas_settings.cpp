#include "data/scene/atlas_settings.h"

#include <set>

#include "data/enum_names.h"
#include "data/error.h"

namespace easel {

const char* registrationMethodName(RegistrationMethod m) {
  return m == RegistrationMethod::Demons ? "demons" : "morphons";
}

std::optional<RegistrationMethod> registrationMethodFromName(const std::string& name) {
  return enumFromName(name, {RegistrationMethod::Demons, RegistrationMethod::Morphons},
                      registrationMethodName);
}

std::string AtlasRoiSettings::problem() const {
  if (templateFile.empty()) return "the atlas needs 'template': the image registered to the volume";
  if (labels.empty()) return "the atlas needs 'labels': at least one label volume";
  std::set<std::string> keys;
  for (const AtlasLabelFile& l : labels) {
    if (l.file.empty()) return "an atlas label entry has no file";
    if (!keys.insert(l.key).second)
      return "two atlas label files have the key '" + l.key + "'; give each its own 'key'";
  }
  if (regions.empty()) return "the atlas needs 'regions': at least one label name or number";
  if (levels < 0 || levels > 12) return "levels must be in [0, 12], got " + std::to_string(levels);
  if (iterations < 0 || iterations > 10000)
    return "iterations must be in [0, 10000], got " + std::to_string(iterations);
  return deEmphasis.problem();
}

void AtlasRoiSettings::validate(const std::string& where) const {
  if (const std::string p = problem(); !p.empty()) throw Error(where + ": " + p);
}

}  // namespace easel
