#pragma once
// One headless GL context per test binary (EASEL_GL_BACKEND picks the backend).
#include <gtest/gtest.h>

#include <memory>

#include "renderer/gl/context.h"

namespace easel::test {

gl::Context& sharedContext();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { sharedContext().makeCurrent(); }
};

}  // namespace easel::test
