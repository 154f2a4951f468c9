#pragma once
// Where the variant cache lives by default, and which compiler its entries belong to.

#include <filesystem>
#include <optional>
#include <string>

namespace jcf::cache {

// $XDG_CACHE_HOME/jcfc, else $HOME/.cache/jcfc (the XDG base directory rule); nullopt when
// neither variable is set (no cache then, rather than a guess).
std::optional<std::filesystem::path> defaultCacheDirectory();

// The running compiler: its version and its executable's size and modification time (as
// ccache's default compiler check), so that a rebuilt jcfc, with any change to its code, its
// embedded uber-shaders or its statically linked glslang/SPIRV-Tools/SPIRV-Cross, starts a
// fresh cache. `libraries` adds the shader libraries' version strings. nullopt when the
// executable cannot be examined: no cache then, since a stale entry could not be told apart.
std::optional<std::string> compilerIdentity(const std::string& version,
                                            const std::string& libraries);

}  // namespace jcf::cache
