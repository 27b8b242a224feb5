#include "data/io/label_names.h"

#include "data/json/json_document.h"
#include "data/json/json_fields.h"

namespace easel {

std::vector<std::string> loadLabelNames(const std::string& path) {
  // Colormaps of a few hundred labels are tens of kB; 16 MiB is a wrong file.
  const std::string text = readTextFile(path, 16u << 20, "label names");
  const JsonDocument doc = parseJsonDocument(text, path);
  const JsonFields fields(path, doc.locator);
  const nlohmann::json* labels = &doc.root;
  std::string pointer;
  if (doc.root.is_object()) {
    labels = JsonFields::member(doc.root, "labels");
    if (!labels)
      fields.fail("", "a label names file needs a \"labels\" array (name of label 0, 1, ...)");
    pointer = "/labels";
  }
  if (!labels->is_array())
    fields.fail(pointer, "expected an array of label names, got " + describeJson(*labels));
  std::vector<std::string> names;
  for (std::size_t i = 0; i < labels->size(); ++i) {
    const nlohmann::json& n = (*labels)[i];
    if (!n.is_string())
      fields.fail(JsonLocator::child(pointer, i),
                  "a label name must be a string, got " + describeJson(n));
    names.push_back(n.get<std::string>());
  }
  return names;
}

}  // namespace easel
