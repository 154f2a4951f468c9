#pragma once
// A GLES context per test and JCF text -> renderer, for the post-effect accuracy tests.

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "compile_test_support.h"
#include "jcf/gles/headless_context.h"
#include "jcf/render/renderer.h"
#include "with_context.h"

namespace jcf::accuracy {

constexpr int kSize = 64;  // the tests' images are kSize x kSize

class PostAccuracy : public gles::test::WithGlesContext<> {
 protected:
  // Compiles `jcf` and builds a kSize x kSize renderer for it (null on failure, test failed).
  std::unique_ptr<render::Renderer> rendererFor(const std::string& jcf) {
    bundle_ = jcf::testing::compileText(jcf).bundle;
    std::string error;
    auto r = render::Renderer::create(bundle_, kSize, kSize, error);
    EXPECT_NE(r, nullptr) << error;
    return r;
  }
  const bundle::Bundle& lastBundle() const { return bundle_; }

 private:
  bundle::Bundle bundle_;
};

}  // namespace jcf::accuracy
