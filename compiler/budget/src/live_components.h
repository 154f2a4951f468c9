#pragma once
// Which components of each SPIR-V value are ever read (private). A backend scalarizes vector
// code and drops the components nobody reads (uProj * p computes 4 rows, the shader keeps
// .z and .w), so the model costs live components only, and an unread value costs nothing.

#include <cstdint>
#include <map>

#include "module.h"

namespace jcf::budget::detail {

using ComponentMask = std::uint32_t;  // bit i: component i (matrices: column-major)

// Live components of every result id in |m|'s functions; an id missing from the map is
// never read. Conservative where it cannot follow (phis, calls, memory): all components.
std::map<std::uint32_t, ComponentMask> liveComponents(const Module& m);

}  // namespace jcf::budget::detail
