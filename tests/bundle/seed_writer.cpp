// Writes the fuzz seed corpus (the sample bundles) into the directory given as argv[1].
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "samples.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bundle_seed_writer DIR\n");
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
  std::printf("wrote %zu seeds to %s\n", seeds.size(), dir.string().c_str());
  return 0;
}
