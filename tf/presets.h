#pragma once
// Built-in transfer functions. They are Easel TF documents (tf/presets/*.json) compiled into
// the library, anchored in physical values (HU for CT), so they stay correct whatever a file's
// storage type or rescale.
#include <string>
#include <vector>

#include "tf/transfer_function.h"

namespace easel {

// ct-bone, ct-soft-tissue, ct-lung, ct-vessels, ct-skin, mr-default, ramp.
std::vector<std::string> presetNames();
bool isPresetName(const std::string& name);
// Throws easel::Error listing the valid names on an unknown one.
TransferFunction presetTransferFunction(const std::string& name);
// The preset's document as shipped.
const std::string& presetDocument(const std::string& name);

}  // namespace easel
