#pragma once
// jcf-render's command line: one molecule with one bundle, or a contact sheet of several
// bundles (columns) against several molecules (rows).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace jcf::render_cli {

struct Labelled {
  std::string label, path;  // "LABEL=PATH" on the command line, else the label is the file stem
};

// --light N=X,Y,Z: the movable light in slot N moved to X,Y,Z (view space, bounding radii).
struct LightMove {
  std::uint32_t slot = 0;
  std::array<float, 3> position{};
};

struct Options {
  std::vector<Labelled> bundles, molecules;
  std::string output, programCache, title;
  int width = 800, height = 600, frames = 1;
  int model = 1;  // PDB/mmCIF: the Nth model in the file (1-based)
  bool sheet = false, stats = false, sizeGiven = false;
  std::vector<LightMove> lights;
  float azimuth = 0, elevation = 0;  // --orbit, degrees: the camera turned about the molecule
  int turntable = 0;                 // --turntable N: N frames, one turn, OUT-000.png ...
};

extern const char* const kUsage;

// False with `error` set on a usage error.
bool parseOptions(int argc, char** argv, Options& options, std::string& error);

}  // namespace jcf::render_cli
