#pragma once
// ParaView colour-map JSON (File > Save colour map / the preset JSON files): an array of
// objects with "Name", "RGBPoints" [x, r, g, b, ...] and optionally "Points" [x, opacity,
// midpoint, sharpness, ...] for opacity. Read into one Points widget.
#include <string>

#include "tf/transfer_function.h"

namespace easel {

// True when `text` is JSON whose top level is a ParaView colour map (an array of objects, or
// one object, with "RGBPoints").
bool looksLikeParaViewColorMap(const std::string& text);
// The first colour map in the file. JsonError / Error naming the file and field on faults.
TransferFunction parseParaViewColorMap(const std::string& text, const std::string& sourceName);
// A ParaView colour map (an array with one object) of `tf` that ParaView and
// parseParaViewColorMap read back; widget functions are sampled at their table's entries.
std::string paraViewColorMapJson(const TransferFunction& tf);

}  // namespace easel
