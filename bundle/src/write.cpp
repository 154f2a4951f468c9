// writeBundle: header, section table, then the sections in kRequiredSections order, each padded
// with zeros to 4 bytes. Every byte comes from the Bundle's values, never from memory layout.
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "byte_writer.h"
#include "jcf/bundle/checksum.h"
#include "jcf/bundle/codec.h"
#include "jcf/bundle/format.h"

namespace jcf::bundle {
namespace {

using detail::ByteWriter;

template <std::size_t N>
void floats(ByteWriter& w, const std::array<float, N>& v) {
  for (float f : v) w.f32(f);
}

void writeMeta(ByteWriter& w, const Bundle& b) {
  w.str(b.compilerVersion);
  w.str(b.sourceName);
  w.bytes(b.sourceHash);
}

void writeCamera(ByteWriter& w, const CameraData& c) {
  w.boolean(c.orthographic);
  floats(w, c.background);
  w.f32(c.fovDegrees);
  w.f32(c.margin);
  floats(w, c.direction);
  floats(w, c.up);
}

void writeLights(ByteWriter& w, const std::vector<RuntimeLight>& lights) {
  w.count(lights.size());
  for (const RuntimeLight& l : lights) {
    w.u32(l.slot);
    w.u32(static_cast<std::uint32_t>(l.kind));
    floats(w, l.position);
    floats(w, l.color);
    w.boolean(l.movable);
    w.boolean(l.castsShadow);
    w.f32(l.shadowStrength);
  }
}

void writeTargets(ByteWriter& w, const std::vector<Target>& targets) {
  w.count(targets.size());
  for (const Target& t : targets) {
    w.str(t.name);
    w.u32(static_cast<std::uint32_t>(t.format));
    w.u32(t.sizeDivisor);
    w.u32(t.fixedSize);
  }
}

void writeProgram(ByteWriter& w, const Program& p) {
  w.str(p.name);
  w.str(p.variantKey);
  w.str(p.vertexSource);
  w.str(p.fragmentSource);
  w.count(p.attributes.size());
  for (const Attribute& a : p.attributes) {
    w.str(a.name);
    w.u32(a.location);
    w.str(a.type);
  }
  w.count(p.samplers.size());
  for (const SamplerBinding& s : p.samplers) {
    w.str(s.name);
    w.u32(s.unit);
  }
  w.count(p.uniformBlocks.size());
  for (const UniformBlockBinding& u : p.uniformBlocks) {
    w.str(u.name);
    w.u32(u.binding);
    w.u32(u.size);
  }
  w.count(p.uniforms.size());
  for (const UniformSlot& u : p.uniforms) {
    w.str(u.name);
    w.str(u.type);
    w.u32(u.arraySize);
  }
  w.count(p.values.size());
  for (const UniformValue& v : p.values) {
    w.str(v.name);
    w.u32(static_cast<std::uint32_t>(v.type));
    w.u32(v.arraySize);
    w.count(v.data.size());
    for (float f : v.data) w.f32(f);
  }
}

void writePrograms(ByteWriter& w, const std::vector<Program>& programs) {
  w.count(programs.size());
  for (const Program& p : programs) writeProgram(w, p);
}

void writePasses(ByteWriter& w, const std::vector<Pass>& passes) {
  w.count(passes.size());
  for (const Pass& p : passes) {
    w.str(p.name);
    w.u32(static_cast<std::uint32_t>(p.kind));
    w.str(p.program);
    w.str(p.object);
    w.count(p.colorTargets.size());
    for (const std::string& t : p.colorTargets) w.str(t);
    w.str(p.depthTarget);
    w.count(p.inputs.size());
    for (const PassInput& in : p.inputs) {
      w.str(in.sampler);
      w.str(in.target);
    }
    w.boolean(p.clearColor);
    w.boolean(p.clearDepth);
    w.boolean(p.depthTest);
    w.boolean(p.depthWrite);
    w.u32(static_cast<std::uint32_t>(p.cull));
    w.i32(p.lightSlot);
  }
}

void writeNoise(ByteWriter& w, const Bundle& b) {
  w.u32(b.noiseSize);
  w.count(b.noiseTexture.size());
  w.bytes(b.noiseTexture);
}

void writeSection(ByteWriter& w, const format::Tag& tag, const Bundle& b) {
  if (tag == format::kMeta) return writeMeta(w, b);
  if (tag == format::kCamera) return writeCamera(w, b.camera);
  if (tag == format::kLights) return writeLights(w, b.lights);
  if (tag == format::kTargets) return writeTargets(w, b.targets);
  if (tag == format::kPrograms) return writePrograms(w, b.programs);
  if (tag == format::kPasses) return writePasses(w, b.passes);
  writeNoise(w, b);
}

}  // namespace

std::vector<std::uint8_t> writeBundle(const Bundle& bundle) {
  constexpr std::size_t kSections = format::kRequiredSections.size();
  ByteWriter w;
  for (char c : kMagic) w.u8(static_cast<std::uint8_t>(c));
  w.u32(kFormatVersion);
  std::size_t headerSizeAt = w.size();
  w.u32(0);  // header size, patched below
  w.u32(static_cast<std::uint32_t>(kSections));
  w.u32(0);  // flags
  w.str(bundle.compilerVersion);
  w.padTo4();
  w.bytes(bundle.sourceHash);
  std::size_t headerCrcAt = w.size();
  w.u32(0);  // header CRC, patched below
  std::size_t headerSize = w.size();
  w.patchU32(headerSizeAt, static_cast<std::uint32_t>(headerSize));

  std::size_t tableAt = w.size();
  for (std::size_t i = 0; i < kSections; ++i) {
    for (char c : format::kRequiredSections[i]) w.u8(static_cast<std::uint8_t>(c));
    w.u32(0);
    w.u32(0);
    w.u32(0);
  }

  for (std::size_t i = 0; i < kSections; ++i) {
    std::size_t begin = w.size();
    writeSection(w, format::kRequiredSections[i], bundle);
    std::size_t end = w.size();
    if (end > std::numeric_limits<std::uint32_t>::max()) return {};
    std::span<const std::uint8_t> payload(w.data().data() + begin, end - begin);
    std::size_t entry = tableAt + i * format::kSectionEntrySize;
    w.patchU32(entry + 4, static_cast<std::uint32_t>(begin));
    w.patchU32(entry + 8, static_cast<std::uint32_t>(end - begin));
    w.patchU32(entry + 12, crc32(payload));
    w.padTo4();
  }
  if (w.overflowed() || w.size() > std::numeric_limits<std::uint32_t>::max()) return {};

  // The header CRC covers the header before the CRC field and the whole section table.
  std::vector<std::uint8_t>& out = w.data();
  std::vector<std::uint8_t> covered(out.begin(),
                                    out.begin() + static_cast<std::ptrdiff_t>(headerCrcAt));
  covered.insert(
      covered.end(), out.begin() + static_cast<std::ptrdiff_t>(tableAt),
      out.begin() + static_cast<std::ptrdiff_t>(tableAt + kSections * format::kSectionEntrySize));
  w.patchU32(headerCrcAt, crc32(covered));
  return std::move(out);
}

}  // namespace jcf::bundle
