#pragma once
// Names of an atlas's labels from a JSON file: an object whose "labels" array gives the name of
// label 0, 1, ... (NiiVue's label colormaps, e.g. Julich-Brain's Julich.json, which also
// carry "R", "G", "B", "A"), or a bare array of names. Empty names are labels without a name.
#include <string>
#include <vector>

namespace easel {

// InputError naming the file for a missing or unreadable file; JsonError with the line for
// malformed JSON, a missing "labels" array, or a name that is not a string.
std::vector<std::string> loadLabelNames(const std::string& path);

}  // namespace easel
