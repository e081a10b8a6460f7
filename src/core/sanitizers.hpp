// Whether this code is built with AddressSanitizer (DEMOPLAN_SANITIZE=ON): the isolated
// loader then limits its helpers through ASan's own options, since an address-space
// limit would fail ASan's shadow memory.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define DP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DP_ASAN 1
#endif
#endif
// ThreadSanitizer (DEMOPLAN_TSAN=ON) reserves its shadow memory the same way.
#if defined(__SANITIZE_THREAD__)
#define DP_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define DP_TSAN 1
#endif
#endif

namespace dp {
#ifdef DP_ASAN
constexpr bool built_with_asan = true;
#else
constexpr bool built_with_asan = false;
#endif
}  // namespace dp
