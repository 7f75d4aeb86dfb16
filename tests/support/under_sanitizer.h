#pragma once
// kUnderSanitizer: true in the ASan/UBSan (clang) and TSan (gcc) trees of ./magcal.sh sanitize.
// Tests use it where a sanitizer changes what can be measured (LD_PRELOAD shims that cannot go
// before the sanitizer's runtime; timing under a 5-15x slowdown), never to hide a finding.
namespace magcal::test {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kUnderSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kUnderSanitizer = true;
#else
inline constexpr bool kUnderSanitizer = false;
#endif
#else
inline constexpr bool kUnderSanitizer = false;
#endif
}  // namespace magcal::test
