#include "common/alloc_counter.hpp"

#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define PARDYN_ALLOC_INTERPOSE 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PARDYN_ALLOC_INTERPOSE 0
#endif
#endif
#ifndef PARDYN_ALLOC_INTERPOSE
#define PARDYN_ALLOC_INTERPOSE 1
#endif

namespace {
thread_local int g_depth = 0;
thread_local std::size_t g_count = 0;
inline void note() {
  if (g_depth > 0) ++g_count;
}
}  // namespace

namespace pardyn_test {
bool alloc_counting_available() { return PARDYN_ALLOC_INTERPOSE != 0; }
AllocationCounter::AllocationCounter() { ++g_depth; g_count = 0; }
AllocationCounter::~AllocationCounter() { --g_depth; }
std::size_t AllocationCounter::count() const { return g_count; }
}  // namespace pardyn_test

#if PARDYN_ALLOC_INTERPOSE
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) { note(); return __libc_malloc(n); }
void* calloc(std::size_t a, std::size_t b) { note(); return __libc_calloc(a, b); }
void* realloc(void* p, std::size_t n) { note(); return __libc_realloc(p, n); }
void* aligned_alloc(std::size_t al, std::size_t n) { note(); return __libc_memalign(al, n); }
int posix_memalign(void** out, std::size_t al, std::size_t n) {
  note();
  *out = __libc_memalign(al, n);
  return *out ? 0 : 12;
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t n) {
  note();
  if (void* p = __libc_malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { note(); return __libc_malloc(n ? n : 1); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { note(); return __libc_malloc(n ? n : 1); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
#endif
