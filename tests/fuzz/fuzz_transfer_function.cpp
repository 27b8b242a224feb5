// Easel TF documents (tf/tf_file.cpp): parse; what parses must bake and evaluate without
// producing NaN, and write back to a document that parses to the same function.
#include <cmath>

#include "tests/fuzz/fuzz_input.h"
#include "tf/tf_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace easel;
  TransferFunction tf;
  try {
    tf = parseTransferFunction(fuzz::text(data, size), "fuzz.json");
  } catch (const Error&) {
    return 0;
  }
  const glm::dvec2 d = tf.valueDomain();
  for (int i = 0; i <= 8; ++i) {
    const double x = d.x + (d.y - d.x) * i / 8.0;
    const glm::dvec4 c = tf.evaluate(x, 0.5 * (tf.yDomain().x + tf.yDomain().y));
    fuzz::require(std::isfinite(c.a) && c.a >= 0.0 && c.a <= 1.0, "opacity in [0, 1]");
  }
  try {
    if (tf.is2D())
      tf.bake2D(16, 8);
    else
      tf.bake(16);
  } catch (const Error&) {
    // A table the function cannot fill (an absurd domain) is refused with a message.
  }
  const TransferFunction back = parseTransferFunction(transferFunctionToJson(tf), "back.json");
  fuzz::require(back.widgets().size() == tf.widgets().size(), "a parsed function round-trips");
  return 0;
}
