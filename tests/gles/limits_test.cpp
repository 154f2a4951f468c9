#include <gtest/gtest.h>

#include <iostream>

#include "gles_fixture.h"
#include "jcf/gles/es_limits.h"

namespace jcf::gles::test {
namespace {

TEST(EsLimitsTest, MinimumsAreTheSpecValues) {
  const EsLimits m = EsLimits::es30Minimums();
  EXPECT_EQ(m.maxVertexUniformVectors, 256);
  EXPECT_EQ(m.maxFragmentUniformVectors, 224);
  EXPECT_EQ(m.maxVaryingVectors, 15);
  EXPECT_EQ(m.maxTextureImageUnits, 16);
  EXPECT_EQ(m.maxDrawBuffers, 4);
  EXPECT_EQ(m.maxUniformBlockSize, 16384);
  EXPECT_EQ(m.maxVertexAttribs, 16);
  EXPECT_TRUE(m.shortfalls(m).empty());
  EsLimits small = m;
  small.maxVaryingVectors = 8;
  const std::vector<std::string> shortfalls = small.shortfalls(m);
  ASSERT_EQ(shortfalls.size(), 1u);
  EXPECT_EQ(shortfalls[0], "GL_MAX_VARYING_VECTORS: 8 < 15");
}

TEST_F(GlesTest, QueriedLimitsMeetEs30Minimums) {
  const EsLimits q = EsLimits::query();
  ASSERT_EQ(checkGlError("EsLimits::query"), "");
  std::cout << "MAX_VERTEX_UNIFORM_VECTORS " << q.maxVertexUniformVectors
            << "\nMAX_FRAGMENT_UNIFORM_VECTORS " << q.maxFragmentUniformVectors
            << "\nMAX_VARYING_VECTORS " << q.maxVaryingVectors << "\nMAX_TEXTURE_IMAGE_UNITS "
            << q.maxTextureImageUnits << "\nMAX_DRAW_BUFFERS " << q.maxDrawBuffers
            << "\nMAX_UNIFORM_BLOCK_SIZE " << q.maxUniformBlockSize << "\nMAX_VERTEX_ATTRIBS "
            << q.maxVertexAttribs << "\n";
  const std::vector<std::string> shortfalls = q.shortfalls(EsLimits::es30Minimums());
  EXPECT_TRUE(shortfalls.empty()) << shortfalls.front();
}

}  // namespace
}  // namespace jcf::gles::test
