#pragma once
// JCF_UNDER_ASAN is 1 in the AddressSanitizer build (clang's feature test), where the GL tests
// keep Mesa single-threaded (gles_environment.cpp says why).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JCF_UNDER_ASAN 1
#endif
#endif
