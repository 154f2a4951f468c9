#include "serve/terminal_qr.h"

#include <qrencode.h>

#include <memory>

namespace jcf::serve {
namespace {

constexpr int kQuietZone = 4;

}  // namespace

std::string terminalQr(const std::string& text, bool colours) {
  // Level M: a phone reads it from a screen at an angle; the URL is short.
  std::unique_ptr<QRcode, decltype(&QRcode_free)> code(
      QRcode_encodeString(text.c_str(), 0, QR_ECLEVEL_M, QR_MODE_8, 1), &QRcode_free);
  if (!code) return {};
  const int width = code->width, side = width + 2 * kQuietZone;
  auto dark = [&](int x, int y) {
    x -= kQuietZone;
    y -= kQuietZone;
    return x >= 0 && y >= 0 && x < width && y < width && (code->data[y * width + x] & 1);
  };
  std::string out;
  for (int y = 0; y < side; y += 2) {
    if (colours) out += "\x1b[30;47m";
    for (int x = 0; x < side; ++x) {
      const bool top = dark(x, y), bottom = y + 1 < side && dark(x, y + 1);
      out += top && bottom ? "\u2588" : top ? "\u2580" : bottom ? "\u2584" : " ";
    }
    if (colours) out += "\x1b[0m";
    out += "\n";
  }
  return out;
}

}  // namespace jcf::serve
