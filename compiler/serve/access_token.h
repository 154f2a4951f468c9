#pragma once
// The secret that admits a request to `jcfc serve --lan`: 128 bits from the OS's random source,
// new each start, carried as the first segment of every URL path (/TOKEN/...), so the page's
// relative URLs carry it without a cookie. Compared in constant time: how far a guess matched
// must not show in how long its refusal took.

#include <string>
#include <string_view>

namespace jcf::serve {

inline constexpr std::size_t kAccessTokenBytes = 16;

// 32 lowercase hex digits from getrandom(2); "" with `error` set when the OS gives none.
std::string newAccessToken(std::string& error);

// a == b, in time that depends on b's length only (b: the secret).
bool constantTimeEquals(std::string_view a, std::string_view b);

// Whether `path` is "/TOKEN" or starts with "/TOKEN/"; constant time in the token's length.
bool pathCarriesToken(std::string_view path, std::string_view token);

}  // namespace jcf::serve
