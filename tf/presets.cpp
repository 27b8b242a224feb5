#include "tf/presets.h"

#include <map>

#include "data/error.h"
#include "data/suggest.h"
#include "tf/tf_file.h"
#include "tf/preset_documents.h"  // generated from tf/presets/*.json

namespace easel {

namespace {
const std::map<std::string, std::string>& documents() {
  static const std::map<std::string, std::string> d = [] {
    std::map<std::string, std::string> m;
    for (const auto& [name, text] : kPresetDocuments) m.emplace(name, text);
    return m;
  }();
  return d;
}
}  // namespace

std::vector<std::string> presetNames() {
  // The order users see in menus: CT first, most used first.
  return {"ct-bone", "ct-soft-tissue", "ct-lung", "ct-vessels", "ct-skin", "mr-default", "ramp"};
}

bool isPresetName(const std::string& name) { return documents().count(name) != 0; }

const std::string& presetDocument(const std::string& name) {
  const auto it = documents().find(name);
  if (it == documents().end())
    throw Error("unknown transfer-function preset '" + name + "'" +
                suggestion(name, presetNames()) + " (known: " + joinNames(presetNames()) + ")");
  return it->second;
}

TransferFunction presetTransferFunction(const std::string& name) {
  return parseTransferFunction(presetDocument(name), "preset " + name + ".json");
}

}  // namespace easel
