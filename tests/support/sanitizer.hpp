#pragma once
// Whether this test binary is built with AddressSanitizer (the asan preset). Its allocator
// maps terabytes of shadow memory at start and, out of memory, reports and aborts instead of
// throwing std::bad_alloc: the tests of memory limits cannot run under it.
namespace raystep::test {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

}  // namespace raystep::test
