#pragma once
// Transfer-function documents: Easel's versioned JSON (docs/transfer-functions.md), standalone
// or inline in a scene, plus the formats users already have (ParaView colour maps, 3D Slicer
// volume properties; tf/import/). Every fault is an error naming the file, line and field.
#include <filesystem>
#include <string>

#include "data/json/json_fields.h"
#include "data/scene/scene.h"
#include "tf/transfer_function.h"

namespace easel {

inline constexpr int kTransferFunctionVersion = 1;
inline constexpr std::uintmax_t kMaxTransferFunctionBytes = 16u << 20;

// Reads the document at `pointer` of a parsed JSON text. `requireVersion`: standalone files
// must say which version they are; a scene's inline entries are covered by the scene's.
TransferFunction readTransferFunction(const nlohmann::json& j, const JsonFields& fields,
                                      const std::string& pointer, const std::string& name,
                                      bool requireVersion);
// An Easel TF document from text; JsonError on any fault.
TransferFunction parseTransferFunction(const std::string& text, const std::string& sourceName);
// A TF file in any supported format, told apart by content (Easel JSON, ParaView colour-map
// JSON, Slicer .vp text). InputError for unreadable files, JsonError / Error for bad contents.
TransferFunction loadTransferFunction(const std::filesystem::path& path);
// The function a scene entry describes (inline document, file or preset).
TransferFunction transferFunctionFromSpec(const TransferFunctionSpec& spec);
// Reads every transfer function of a scene, so that a scene's faults all surface when it is
// loaded rather than when a volume first needs its function.
void checkTransferFunctions(const Scene& scene);

// Versioned Easel JSON that parseTransferFunction reads back to an equal function.
std::string transferFunctionToJson(const TransferFunction& tf);
// An inline scene entry holding `tf` (for scenes built in code).
TransferFunctionSpec inlineSpec(const TransferFunction& tf);
// Writes to a temporary file beside `path` and renames it over, so a failure never leaves a
// half-written file; refuses (InputError) to replace a file that is not a transfer function.
void saveTransferFunction(const TransferFunction& tf, const std::filesystem::path& path);

}  // namespace easel
