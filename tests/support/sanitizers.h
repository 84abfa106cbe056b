// MCL_UNDER_ASAN: 1 when this test is built with AddressSanitizer (gcc or clang), else 0. Under
// ASan malloc is the sanitizer's own allocator: freed memory stays in quarantine and mallopt
// does not steer it, so tests of resident size or heap placement hold only without it.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define MCL_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MCL_UNDER_ASAN 1
#endif
#endif
#ifndef MCL_UNDER_ASAN
#define MCL_UNDER_ASAN 0
#endif
