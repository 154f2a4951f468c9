#pragma once
// Decoders of the known section payloads into a Bundle (internal). Each reads one section
// completely; errors are left in the reader.

#include "jcf/bundle/bundle.h"
#include "section_reader.h"

namespace jcf::bundle::detail {

void decodeMeta(SectionReader& r, Bundle& b);
void decodeCamera(SectionReader& r, CameraData& c);
void decodeLights(SectionReader& r, std::vector<RuntimeLight>& lights);
void decodeTargets(SectionReader& r, std::vector<Target>& targets);
void decodePrograms(SectionReader& r, std::vector<Program>& programs);
void decodePasses(SectionReader& r, std::vector<Pass>& passes);
void decodeNoise(SectionReader& r, Bundle& b);

}  // namespace jcf::bundle::detail
