// RAII GL objects, the allocation registry, GL limits and the GPU budget.
#include <string>

#include "data/error.h"
#include "tests/renderer/gl_test_support.h"

namespace easel::gl {
namespace {

class GlObjects : public ::testing::Test {
 protected:
  void SetUp() override { ctx_ = createHeadlessContext(); }
  void TearDown() override { setGpuBudget(0); }
  std::unique_ptr<Context> ctx_;
};

std::string limitMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const LimitError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected easel::LimitError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected easel::LimitError";
  return {};
}

TEST_F(GlObjects, BufferMoveZeroesTheSourceAndTheRegistryDrains) {
  const std::size_t base = liveAllocationBytes();
  const std::size_t baseCount = liveAllocations().size();
  GLuint id = 0;
  {
    Buffer a = Buffer::create(4096, nullptr, GL_DYNAMIC_STORAGE_BIT, "move test");
    id = a.id();
    ASSERT_NE(id, 0u);
    EXPECT_EQ(liveAllocationBytes(), base + 4096);
    ASSERT_EQ(liveAllocations().size(), baseCount + 1);
    EXPECT_EQ(liveAllocations().back().kind, "buffer");
    EXPECT_EQ(liveAllocations().back().label, "move test");
    EXPECT_EQ(liveAllocations().back().bytes, 4096u);

    Buffer b(std::move(a));
    EXPECT_EQ(a.id(), 0u);
    EXPECT_EQ(a.size(), 0u);
    EXPECT_FALSE(a);
    EXPECT_EQ(b.id(), id);
    EXPECT_EQ(b.size(), 4096u);
    EXPECT_EQ(liveAllocationBytes(), base + 4096);  // moving neither adds nor frees

    Buffer c = Buffer::create(1000, nullptr, 0, "overwritten");
    const GLuint cid = c.id();
    EXPECT_EQ(liveAllocationBytes(), base + 5096);
    c = std::move(b);  // frees c's old buffer
    EXPECT_EQ(c.id(), id);
    EXPECT_EQ(b.id(), 0u);
    EXPECT_EQ(glIsBuffer(cid), GL_FALSE);
    EXPECT_EQ(liveAllocationBytes(), base + 4096);
    EXPECT_EQ(glIsBuffer(id), GL_TRUE);
  }
  EXPECT_EQ(glIsBuffer(id), GL_FALSE);
  EXPECT_EQ(liveAllocationBytes(), base);
  EXPECT_EQ(liveAllocations().size(), baseCount);
}

TEST_F(GlObjects, TextureMoveZeroesTheSourceAndTheRegistryDrains) {
  const std::size_t base = liveAllocationBytes();
  GLuint id = 0;
  {
    Texture t = Texture::create3D(GL_R16, 8, 4, 2, 8 * 4 * 2 * 2, "volume 0 voxels (R16)");
    id = t.id();
    EXPECT_EQ(glIsTexture(id), GL_TRUE);
    EXPECT_EQ(liveAllocations().back().kind, "texture3d");
    EXPECT_EQ(liveAllocationBytes(), base + 128);
    Texture u;
    EXPECT_FALSE(u);
    u = std::move(t);
    EXPECT_EQ(t.id(), 0u);
    EXPECT_EQ(u.id(), id);
    Texture v(std::move(u));
    EXPECT_EQ(u.id(), 0u);
    EXPECT_EQ(v.id(), id);
    EXPECT_EQ(liveAllocationBytes(), base + 128);
    GLint depth = 0;
    glGetTextureLevelParameteriv(v.id(), 0, GL_TEXTURE_DEPTH, &depth);
    EXPECT_EQ(depth, 2);
    const Texture t1 = Texture::create1D(GL_RGBA8, 256, 1024, "tf lut");
    EXPECT_EQ(liveAllocations().back().kind, "texture1d");
    EXPECT_EQ(liveAllocationBytes(), base + 128 + 1024);
  }
  EXPECT_EQ(glIsTexture(id), GL_FALSE);
  EXPECT_EQ(liveAllocationBytes(), base);
}

TEST_F(GlObjects, ProgramMoveZeroesTheSource) {
  Program p = shader::buildCompute("test/pattern.comp.glsl", {{"WIDTH", "16"}, {"PATTERN_SALT", "0"}});
  const GLuint id = p.id();
  ASSERT_NE(id, 0u);
  Program q(std::move(p));
  EXPECT_EQ(p.id(), 0u);
  EXPECT_EQ(q.id(), id);
  EXPECT_EQ(glIsProgram(id), GL_TRUE);
  q = Program();
  EXPECT_EQ(glIsProgram(id), GL_FALSE);
}

TEST_F(GlObjects, Texture3DOverTheSizeLimitNamesIt) {
  GLint limit = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limit);
  const std::size_t base = liveAllocationBytes();
  const int n = limit + 1;
  const std::string msg = limitMessage([&] {
    Texture::create3D(GL_R8, n, n, n, std::size_t(n) * n * n, "huge volume");
  });
  EXPECT_NE(msg.find("GL_MAX_3D_TEXTURE_SIZE = " + std::to_string(limit)), std::string::npos) << msg;
  EXPECT_NE(msg.find("size " + std::to_string(n)), std::string::npos) << msg;
  EXPECT_NE(msg.find("'huge volume'"), std::string::npos) << msg;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));  // refused before GL saw it
  EXPECT_EQ(liveAllocationBytes(), base);
  // One dimension over is enough.
  limitMessage([&] { Texture::create3D(GL_R8, 4, 4, n, 16u * n, "thin"); });
  limitMessage([&] { Texture::create2D(GL_R8, 1 << 20, 1, 1 << 20, "wide"); });
}

TEST_F(GlObjects, OutOfMemoryIsALimitError) {
  // 4 GiB: llvmpipe answers GL_OUT_OF_MEMORY instead of allocating.
  const std::size_t bytes = std::size_t(2048) * 2048 * 1024;
  const std::size_t base = liveAllocationBytes();
  const std::string msg = limitMessage([&] {
    Texture::create3D(GL_R8, 2048, 2048, 1024, bytes, "4 GiB volume");
  });
  EXPECT_NE(msg.find("GL_OUT_OF_MEMORY"), std::string::npos) << msg;
  EXPECT_EQ(liveAllocationBytes(), base);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlObjects, BudgetRefusesWhatWouldExceedIt) {
  setGpuBudget(1 << 20);
  EXPECT_EQ(gpuBudget(), 1u << 20);
  const std::size_t base = liveAllocationBytes();
  ASSERT_EQ(base, 0u);
  const Buffer half = Buffer::create(512 * 1024, nullptr, 0, "first half");
  const std::string msg = limitMessage([] {
    Texture::create2D(GL_RGBA8, 512, 384, 512 * 384 * 4, "too much");
  });
  EXPECT_NE(msg.find("'too much'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 786432 bytes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("524288 bytes (0.5 MiB) are live"), std::string::npos) << msg;
  EXPECT_NE(msg.find("budget is 1048576 bytes"), std::string::npos) << msg;
  EXPECT_EQ(liveAllocationBytes(), 512u * 1024);
  limitMessage([] { Buffer::create(512 * 1024 + 1, nullptr, 0, "one byte over"); });
  // Exactly up to the budget is allowed.
  const Buffer rest = Buffer::create(512 * 1024, nullptr, 0, "second half");
  setGpuBudget(0);
  const Texture fine = Texture::create2D(GL_RGBA8, 512, 384, 512 * 384 * 4, "now fine");
  EXPECT_TRUE(fine);
}

TEST_F(GlObjects, RejectsEmptyRequests) {
  EXPECT_THROW(Buffer::create(0, nullptr, 0, "empty"), Error);
  EXPECT_THROW(Texture::create3D(GL_R8, 0, 4, 4, 0, "flat"), Error);
  EXPECT_THROW(Texture::create2D(GL_R8, 4, -1, 0, "negative"), Error);
}

TEST_F(GlObjects, BadFormatIsAnErrorAndLeavesNothingBehind) {
  const std::size_t count = liveAllocations().size();
  EXPECT_THROW(Texture::create2D(GL_RGBA, 4, 4, 64, "unsized format"), Error);
  EXPECT_EQ(liveAllocations().size(), count);
}

TEST_F(GlObjects, CheckErrorReportsWhat) {
  glEnable(0xFFFF);  // GL_INVALID_ENUM
  try {
    checkError("enabling nonsense");
    FAIL() << "expected easel::Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "enabling nonsense: GL_INVALID_ENUM");
  }
  EXPECT_NO_THROW(checkError("nothing"));
}

TEST(GlObjectsWithoutContext, AllocationNeedsACurrentContext) {
  { const auto ctx = createHeadlessContext(); }  // loaded pointers, then no context
  ASSERT_EQ(currentContext(), nullptr);
  try {
    Buffer::create(16, nullptr, 0, "orphan");
    FAIL() << "expected easel::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no current GL context"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Texture::create3D(GL_R8, 2, 2, 2, 8, "orphan"), Error);
  EXPECT_THROW(shader::buildCompute("test/pattern.comp.glsl"), Error);
  EXPECT_EQ(liveAllocationBytes(), 0u);
}

}  // namespace
}  // namespace easel::gl
