// parseTrxHeader: header.json through Easel's JSON helpers (line numbers, typed fields), its
// JsonErrors turned into InputErrors naming the TRX file.
#include "data/io/trx_header.h"

#include <limits>

#include "data/error.h"
#include "data/json/json_document.h"
#include "data/json/json_fields.h"

namespace easel::io {

TrxHeader parseTrxHeader(const std::string& text, const std::string& trxPath) {
  try {
    const JsonDocument doc = parseJsonDocument(text, "header.json");
    const JsonFields f(doc.source, doc.locator);
    f.expectObject(doc.root, "");
    auto require = [&](const char* key) -> const nlohmann::json& {
      const nlohmann::json* v = JsonFields::member(doc.root, key);
      if (!v) f.fail("", std::string("missing key ") + key);
      return *v;
    };
    TrxHeader h;
    const nlohmann::json& dims = require("DIMENSIONS");
    const std::string dimsAt = JsonFields::at("", "DIMENSIONS");
    if (!dims.is_array() || dims.size() != 3)
      f.fail(dimsAt, "expected an array of 3 integers, got " + describeJson(dims));
    for (std::size_t a = 0; a < 3; ++a)
      h.dimensions[a] =
          int(f.integer(dims[a], JsonFields::at(dimsAt, a), 1, std::numeric_limits<int>::max()));

    const nlohmann::json& affine = require("VOXEL_TO_RASMM");
    const std::string affineAt = JsonFields::at("", "VOXEL_TO_RASMM");
    if (!affine.is_array() || affine.size() != 4)
      f.fail(affineAt, "expected 4 rows of 4 numbers, got " + describeJson(affine));
    const NumberRange finite{-std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::max()};
    for (std::size_t r = 0; r < 4; ++r) {
      const auto row = f.numbers(affine[r], JsonFields::at(affineAt, r), 4, finite);
      for (int c = 0; c < 4; ++c)
        h.voxelToRasmm[c][int(r)] = row[std::size_t(c)];  // glm: [col][row]
    }
    h.vertices =
        f.integer(require("NB_VERTICES"), JsonFields::at("", "NB_VERTICES"), 0, kMaxTrxCount);
    h.streamlines =
        f.integer(require("NB_STREAMLINES"), JsonFields::at("", "NB_STREAMLINES"), 0, kMaxTrxCount);
    return h;
  } catch (const JsonError& e) {
    throw InputError(trxPath, e.what());
  }
}

}  // namespace easel::io
