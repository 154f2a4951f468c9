// Writes the fuzz seed corpus into the directory given as argv[1]: the sample bundles, and a
// copy of every further argument (compiled bundles).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "samples.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bundle_seed_writer DIR [BUNDLE...]\n");
    return 2;
  }
  std::filesystem::path dir(argv[1]);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  struct Seed {
    const char* name;
    jcf::bundle::Bundle bundle;
  };
  const std::vector<Seed> seeds{{"full.jcfb", jcf::bundle::testing::fullBundle()},
                                {"small.jcfb", jcf::bundle::testing::smallBundle()},
                                {"default.jcfb", jcf::bundle::Bundle{}}};
  for (const Seed& s : seeds) {
    std::vector<std::uint8_t> bytes = jcf::bundle::writeBundle(s.bundle);
    std::ofstream out(dir / s.name, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "cannot write %s\n", (dir / s.name).string().c_str());
      return 1;
    }
  }
  for (int i = 2; i < argc; ++i) {
    std::filesystem::path from(argv[i]);
    std::filesystem::copy_file(from, dir / from.filename(),
                               std::filesystem::copy_options::overwrite_existing, ec);
    if (ec) {
      std::fprintf(stderr, "cannot copy %s: %s\n", argv[i], ec.message().c_str());
      return 1;
    }
  }
  std::printf("wrote %zu seeds and copied %d bundles to %s\n", seeds.size(), argc - 2,
              dir.string().c_str());
  return 0;
}
