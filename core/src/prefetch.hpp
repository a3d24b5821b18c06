// A hint that `address` will be read (or written) soon, for the places where
// the next cache miss on a large TIN is known before it is needed; nothing
// where the compiler has no such builtin.
#pragma once

namespace tin::detail {

inline void prefetch(const void* address) {
#if defined(__GNUC__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

}  // namespace tin::detail
