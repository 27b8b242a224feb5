#include "tests/raycast/gpu_fixture.h"

namespace easel::test {

gl::Context& sharedContext() {
  static std::unique_ptr<gl::Context> ctx = gl::createHeadlessContext();
  return *ctx;
}

}  // namespace easel::test
