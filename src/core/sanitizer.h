// Whether this build runs under AddressSanitizer: gcc defines __SANITIZE_ADDRESS__, clang answers
// __has_feature(address_sanitizer). HTAMP_UNDER_ASAN for the preprocessor, kUnderAddressSanitizer for code.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define HTAMP_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HTAMP_UNDER_ASAN 1
#endif
#endif

namespace htamp {

#if defined(HTAMP_UNDER_ASAN)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

}  // namespace htamp
