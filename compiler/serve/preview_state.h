#pragma once
// What `jcfc serve` tells its page, per config: the latest compile's diagnostics and budget, and
// the last bundle that was built (an edit with errors keeps it drawing). Written by the watcher
// thread, read by the HTTP threads; server-sent-event streams wait here for the next change.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "serve/device_frame_time.h"
#include "session/compile_step.h"

namespace jcf::serve {

class PreviewState {
 public:
  // Each config's file as given on the command line; bundle URLs are /bundle/INDEX/STEM.bundle
  // (the page gets them relative: bundle/INDEX/STEM.bundle?v=VERSION). `profile` is the one the
  // configs are costed on.
  PreviewState(std::vector<std::string> configs, const budget::Profile& profile);

  // A compile of config `index` finished after `milliseconds`.
  void publish(std::size_t index, const session::CompileStep& step, double milliseconds);
  // The last built bundle at that URL path, or null.
  std::shared_ptr<const std::vector<std::uint8_t>> bundle(const std::string& urlPath) const;
  // The budget's estimate for config `index`, if `bundleVersion` is its latest built bundle.
  std::optional<BudgetEstimate> estimate(std::size_t index, std::uint64_t bundleVersion) const;
  // The events (JSON text, one per config) newer than `seen`, waiting up to `timeout` for one;
  // `seen` advances. Empty on timeout or after stop().
  std::vector<std::string> eventsAfter(std::uint64_t& seen, std::chrono::milliseconds timeout);
  void stop();
  bool stopped() const;

 private:
  struct Entry {
    std::string file;
    std::string bundleUrl;
    std::shared_ptr<const std::vector<std::uint8_t>> bundle;
    std::uint64_t bundleVersion = 0;
    std::optional<BudgetEstimate> estimate;  // of the bundle at bundleVersion
    std::string event;
    std::uint64_t sequence = 0;
  };
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Entry> entries_;
  std::string profileName_;
  int referenceWidth_ = 0, referenceHeight_ = 0;
  std::uint64_t sequence_ = 0;
  bool stopped_ = false;
};

}  // namespace jcf::serve
