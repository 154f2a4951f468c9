#include "options.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace jcf::render_cli {

const char* const kUsage = R"(jcf-render - render molecules with JCF bundles, headless

Usage:
  jcf-render --bundle B --molecule FILE -o OUT.png [--size WxH] [--frames N] [--model N] [--stats]
  jcf-render --sheet --bundle B1 --bundle B2 ... --molecule F1 --molecule F2 ... -o SHEET.png
             [--size WxH] [--title TEXT]

  --bundle B          a bundle written by `jcfc compile`
  --molecule FILE     .xyz, .mol/.sdf (V2000), .pdb/.ent, .cif/.mmcif (PDB and mmCIF also .gz),
                      .cml
  --model N           PDB/mmCIF: render the Nth model in the file (default 1; 1-based, in file
                      order, not the MODEL number); each atom shows its alternate location of
                      highest occupancy
  -o OUT.png          the image (written atomically)
  --size WxH          output size in pixels (default 800x600; with --sheet the size of one cell,
                      default 400x300)
  --frames N          render N frames (default 1); the last one is written
  --light N=X,Y,Z     move the movable light in slot N (the JCF's lights in order, from 0) to
                      X,Y,Z (each within +-10000): view space, in bounding radii of the
                      molecule, as in the JCF;
                      a light the JCF did not mark "movable" is baked in: an error (repeatable)
  --orbit AZ,EL       turn the camera about the molecule by AZ degrees about the vertical axis,
                      then EL degrees up (default 0,0: the JCF's camera)
  --turntable N       N frames of one turn about the vertical axis (from the --orbit azimuth):
                      OUT.png becomes OUT-000.png ... OUT-(N-1).png
  --stats             print the program build time, per-pass time of the last frame
                      (glFinish-bracketed wall time) and the mean frame time
  --program-cache DIR keep linked program binaries in DIR (glProgramBinary) so that the next
                      start links without compiling
  --sheet             a contact sheet like the paper's Table 1: one column per bundle, one row
                      per molecule, labelled; give labels as LABEL=PATH (default: file stem)
  --title TEXT        the sheet's title line

Exit status: 0 written, 1 error (bad bundle, molecule, driver), 2 usage error.
)";

namespace {

// Finite and within +-10^4 (bounding radii, degrees): far beyond any useful value, well inside
// what the shaders' floats normalize.
bool finite(const std::array<float, 3>& v) {
  for (float c : v)
    if (!std::isfinite(c) || std::abs(c) > 1e4f) return false;
  return true;
}

Labelled labelled(const std::string& value) {
  const auto eq = value.find('=');
  if (eq != std::string::npos && eq > 0 && value.find('/') > eq)
    return {value.substr(0, eq), value.substr(eq + 1)};
  std::string stem = std::filesystem::path(value).stem().string();
  if (!stem.empty()) stem[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(stem[0])));
  return {stem, value};
}

}  // namespace

bool parseOptions(int argc, char** argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    std::string v;
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) {
        error = a + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--bundle" || a == "--molecule") {
      if (!value(v)) return false;
      (a == "--bundle" ? o.bundles : o.molecules).push_back(labelled(v));
    } else if (a == "-o" || a == "--output") {
      if (!value(o.output)) return false;
    } else if (a == "--program-cache") {
      if (!value(o.programCache)) return false;
    } else if (a == "--title") {
      if (!value(o.title)) return false;
    } else if (a == "--size") {
      if (!value(v)) return false;
      if (std::sscanf(v.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 1 ||
          o.height < 1 || o.width > 16384 || o.height > 16384) {
        error = "--size wants WxH with 1..16384, e.g. 800x600, got '" + v + "'";
        return false;
      }
      o.sizeGiven = true;
    } else if (a == "--frames") {
      if (!value(v)) return false;
      if (std::sscanf(v.c_str(), "%d", &o.frames) != 1 || o.frames < 1 || o.frames > 100000) {
        error = "--frames wants 1..100000, got '" + v + "'";
        return false;
      }
    } else if (a == "--model") {
      if (!value(v)) return false;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%d%c", &o.model, &rest) != 1 || o.model < 1) {
        error =
            "--model wants a model number 1, 2, ... (the Nth model in the file), got '" + v + "'";
        return false;
      }
    } else if (a == "--light") {
      if (!value(v)) return false;
      LightMove move;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%u=%f,%f,%f%c", &move.slot, &move.position[0], &move.position[1],
                      &move.position[2], &rest) != 4 ||
          !finite(move.position)) {
        error = "--light wants SLOT=X,Y,Z, e.g. 1=-2,0,1.5, got '" + v + "'";
        return false;
      }
      o.lights.push_back(move);
    } else if (a == "--orbit") {
      if (!value(v)) return false;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%f,%f%c", &o.azimuth, &o.elevation, &rest) != 2 ||
          !finite({o.azimuth, o.elevation, 0}) || std::abs(o.elevation) > 90) {
        error =
            "--orbit wants AZIMUTH,ELEVATION in degrees, elevation in [-90, 90], got '" + v + "'";
        return false;
      }
    } else if (a == "--turntable") {
      if (!value(v)) return false;
      char rest = 0;
      if (std::sscanf(v.c_str(), "%d%c", &o.turntable, &rest) != 1 || o.turntable < 1 ||
          o.turntable > 3600) {
        error = "--turntable wants a number of frames 1..3600, got '" + v + "'";
        return false;
      }
    } else if (a == "--stats") {
      o.stats = true;
    } else if (a == "--sheet") {
      o.sheet = true;
    } else {
      error = "unknown argument '" + a + "'";
      return false;
    }
  }
  if (o.bundles.empty() || o.molecules.empty() || o.output.empty()) {
    error = "--bundle, --molecule and -o are required";
    return false;
  }
  if (!o.sheet && (o.bundles.size() > 1 || o.molecules.size() > 1)) {
    error = "several --bundle or --molecule need --sheet";
    return false;
  }
  if (o.sheet && o.turntable > 0) {
    error = "--turntable writes one molecule's frames: it does not combine with --sheet";
    return false;
  }
  if (o.sheet && !o.sizeGiven) {
    o.width = 400;
    o.height = 300;
  }
  if (o.sheet &&
      (static_cast<long long>(o.width) * static_cast<long long>(o.bundles.size()) > 16384 ||
       static_cast<long long>(o.height) * static_cast<long long>(o.molecules.size()) > 16384)) {
    error = "the sheet would be wider or taller than 16384 pixels: use a smaller --size";
    return false;
  }
  return true;
}

}  // namespace jcf::render_cli
