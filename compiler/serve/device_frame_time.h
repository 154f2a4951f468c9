#pragma once
// The frame time a preview page measured on its device, posted to `jcfc serve` (POST
// frame-time): read from the page's JSON under stated bounds (the sender is a network client),
// put beside the budget's estimate in one line the page and the terminal both show, and kept as
// one JSON line per measurement for calibrating the budget later (--record).

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace jcf::serve {

struct DeviceFrameTime {
  std::size_t config = 0;           // the config's index on the command line
  std::uint64_t bundleVersion = 0;  // the bundle the page drew
  std::string renderer;             // the device's GL renderer string (printable ASCII only)
  int width = 0, height = 0;        // the rendered size, pixels
  std::string method;               // "gpu-timer" or "raf-interval"
  int frames = 0;                   // how many frames the figure is the median of
  double frameMs = 0;               // the median frame time
  double fps() const { return 1000.0 / frameMs; }
};

// What the budget said of the bundle the page drew.
struct BudgetEstimate {
  std::string configFile;
  std::string configDigest;  // SHA-256 of the JCF text, hex
  std::string profile;
  int referenceWidth = 0, referenceHeight = 0;
  double fps = 0;  // the report's estimate (the lower of cycles and bandwidth); inf: unbounded
};

// The measurement, or what is wrong with the body (for a 400 reply).
std::variant<DeviceFrameTime, std::string> parseDeviceFrameTime(std::string_view body,
                                                                std::size_t configCount);

// "budget: 36 fps on mid-range (1920x1080); this device: 24.0 fps (41.7 ms, GPU timer, median
// of 60 frames) at 1080x2200, Mali-G57".
std::string comparisonLine(const DeviceFrameTime& device, const BudgetEstimate& budget);

// One JSON line (no line break) for --record, stamped with `utcTime` (ISO 8601).
std::string recordLine(const DeviceFrameTime& device, const BudgetEstimate& budget,
                       const std::string& utcTime);

}  // namespace jcf::serve
