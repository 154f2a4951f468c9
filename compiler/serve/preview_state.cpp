#include "serve/preview_state.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "jcf/bundle/checksum.h"
#include "jcf/diagnostics_json.h"
#include "jcf/spirv/types.hpp"

namespace jcf::serve {
namespace {

using ojson = nlohmann::ordered_json;

// Line `line` (1-based) of `text`, without its line break; "" beyond the end.
std::string lineOf(std::string_view text, int line) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  std::size_t end = text.find('\n', start);
  std::string_view found = text.substr(start, end == std::string_view::npos ? end : end - start);
  if (!found.empty() && found.back() == '\r') found.remove_suffix(1);
  // A minified JCF is one long line: the page shows at most this much of it.
  return std::string(found.substr(0, 400));
}

std::string sha256Hex(std::string_view text) {
  return bundle::hex(
      bundle::sha256({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
}

}  // namespace

PreviewState::PreviewState(std::vector<std::string> configs, const budget::Profile& profile)
    : profileName_(profile.name),
      referenceWidth_(static_cast<int>(profile.frame.referenceWidth)),
      referenceHeight_(static_cast<int>(profile.frame.referenceHeight)) {
  for (std::size_t i = 0; i < configs.size(); ++i) {
    Entry e;
    e.file = configs[i];
    e.bundleUrl = "/bundle/" + std::to_string(i) + "/" +
                  std::filesystem::path(configs[i]).stem().string() + ".bundle";
    entries_.push_back(std::move(e));
  }
}

void PreviewState::publish(std::size_t index, const session::CompileStep& step,
                           double milliseconds) {
  ojson diagnostics = ojson::array();
  for (const Diagnostic& d : step.diagnostics.items()) {
    ojson item = toJson(d);
    item["lineText"] = lineOf(step.text, d.position.line);
    diagnostics.push_back(std::move(item));
  }
  std::string internal;
  if (step.compiled && !step.compiled->ok())
    internal = spirv::formatDiagnostics(step.compiled->diagnostics) +
               "compilation failed (a compiler bug: please report it with this JCF)";
  else if (step.built() && step.bundleBytes.empty())
    internal = "the bundle exceeds the format's 32-bit sizes";

  std::lock_guard lock(mutex_);
  Entry& e = entries_.at(index);
  const bool fresh = step.built() && !step.bundleBytes.empty();
  if (fresh) {
    e.bundle = std::make_shared<const std::vector<std::uint8_t>>(step.bundleBytes);
    ++e.bundleVersion;
    e.estimate =
        BudgetEstimate{e.file,          sha256Hex(step.text), profileName_,
                       referenceWidth_, referenceHeight_,     step.report->frame.fps.estimate()};
  }
  ojson event{{"index", index},
              {"file", e.file},
              {"ok", fresh},
              {"milliseconds", milliseconds},
              {"diagnostics", diagnostics},
              {"internalError", internal}};
  // The budget of what is drawn: this compile's when it built, else the kept bundle's is
  // already on the page, so none is sent.
  if (fresh) {
    event["bundle"] = e.bundleUrl.substr(1) + "?v=" + std::to_string(e.bundleVersion);
    event["bundleVersion"] = e.bundleVersion;
    event["budget"] = report::renderJson(*step.report);
    event["budgetText"] = report::renderText(*step.report);
    event["withinBudget"] = step.report->pass();
  } else if (e.bundle) {
    event["bundle"] = e.bundleUrl.substr(1) + "?v=" + std::to_string(e.bundleVersion);
    event["bundleVersion"] = e.bundleVersion;
  }
  e.event = event.dump();
  e.sequence = ++sequence_;
  changed_.notify_all();
}

std::shared_ptr<const std::vector<std::uint8_t>> PreviewState::bundle(
    const std::string& urlPath) const {
  std::lock_guard lock(mutex_);
  for (const Entry& e : entries_)
    if (e.bundleUrl == urlPath) return e.bundle;
  return nullptr;
}

std::optional<BudgetEstimate> PreviewState::estimate(std::size_t index,
                                                     std::uint64_t bundleVersion) const {
  std::lock_guard lock(mutex_);
  if (index >= entries_.size() || entries_[index].bundleVersion != bundleVersion) return {};
  return entries_[index].estimate;
}

std::vector<std::string> PreviewState::eventsAfter(std::uint64_t& seen,
                                                   std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return stopped_ || sequence_ > seen; });
  std::vector<std::string> events;
  if (stopped_) return events;
  for (const Entry& e : entries_)
    if (e.sequence > seen && !e.event.empty()) events.push_back(e.event);
  seen = sequence_;
  return events;
}

void PreviewState::stop() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
  changed_.notify_all();
}

bool PreviewState::stopped() const {
  std::lock_guard lock(mutex_);
  return stopped_;
}

}  // namespace jcf::serve
