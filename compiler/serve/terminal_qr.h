#pragma once
// A QR code of the preview's URL drawn in the terminal, so a phone's camera opens it: Debian's
// libqrencode, two modules per character cell with Unicode half blocks, dark modules as ink,
// inside the standard 4-module quiet zone.

#include <string>

namespace jcf::serve {

// The lines of the code (each ends with '\n'); "" when the text does not fit a QR code. With
// `colours`, each line is wrapped in ANSI black-on-white, so it scans on a dark terminal too.
std::string terminalQr(const std::string& text, bool colours);

}  // namespace jcf::serve
