#pragma once
// A fresh headless GLES context for every test of a fixture: `WithGlesContext<Base>` adds it to
// any gtest base (::testing::Test, ::testing::TestWithParam<T>). No context is a failure, never
// a skip. A fixture that needs more setup overrides SetUp() and calls this one first.

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "jcf/gles/headless_context.h"

namespace jcf::gles::test {

template <class Base = ::testing::Test>
class WithGlesContext : public Base {
 protected:
  void SetUp() override {
    std::string error;
    context_ = HeadlessContext::create(error);
    ASSERT_TRUE(context_) << "no headless GLES context: " << error;
  }
  std::optional<HeadlessContext> context_;
};

}  // namespace jcf::gles::test
