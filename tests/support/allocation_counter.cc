// The counting replacements of the global allocation functions (see allocation_counter.h).

#include "tests/support/allocation_counter.h"

#include <malloc.h>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* p);
}

namespace {

std::atomic<bool> armed{false};
std::atomic<long> allocations{0};

void Count() {
  if (armed.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

// Heap bytes held, always counted; the peak since the last StartMeasuringPeakBytes.
std::atomic<long> live_bytes{0};
std::atomic<long> base_bytes{0};
std::atomic<long> peak_bytes{0};

void* Held(void* p) {
  if (!p) return p;
  const long now =
      live_bytes.fetch_add(static_cast<long>(malloc_usable_size(p)), std::memory_order_relaxed) +
      static_cast<long>(malloc_usable_size(p));
  long peak = peak_bytes.load(std::memory_order_relaxed);
  while (now > peak && !peak_bytes.compare_exchange_weak(peak, now)) {
  }
  return p;
}

void Released(void* p) {
  if (p) live_bytes.fetch_sub(static_cast<long>(malloc_usable_size(p)), std::memory_order_relaxed);
}

}  // namespace

namespace mrcov::test_support {

void StartCountingAllocations() {
  allocations = 0;
  armed = true;
}

long StopCountingAllocations() {
  armed = false;
  return allocations.load();
}

void StartMeasuringPeakBytes() {
  base_bytes = live_bytes.load();
  peak_bytes = live_bytes.load();
}

long PeakBytes() { return peak_bytes.load() - base_bytes.load(); }

}  // namespace mrcov::test_support

extern "C" {
void* malloc(size_t size) {
  Count();
  return Held(__libc_malloc(size));
}
void* calloc(size_t count, size_t size) {
  Count();
  return Held(__libc_calloc(count, size));
}
void* realloc(void* p, size_t size) {
  Count();
  Released(p);
  return Held(__libc_realloc(p, size));
}
void* aligned_alloc(size_t alignment, size_t size) {
  Count();
  return Held(__libc_memalign(alignment, size));
}
void* memalign(size_t alignment, size_t size) {
  Count();
  return Held(__libc_memalign(alignment, size));
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  Count();
  *out = Held(__libc_memalign(alignment, size));
  return *out ? 0 : ENOMEM;
}
void free(void* p) {
  Released(p);
  __libc_free(p);
}
}

void* operator new(size_t size) {
  Count();
  if (void* p = __libc_malloc(size ? size : 1)) return Held(p);
  throw std::bad_alloc();
}
void* operator new[](size_t size) { return operator new(size); }
void* operator new(size_t size, std::align_val_t alignment) {
  Count();
  if (void* p = __libc_memalign(static_cast<size_t>(alignment), size ? size : 1)) return Held(p);
  throw std::bad_alloc();
}
void* operator new[](size_t size, std::align_val_t alignment) {
  return operator new(size, alignment);
}
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, size_t) noexcept { free(p); }
void operator delete[](void* p, size_t) noexcept { free(p); }
void operator delete(void* p, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { free(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { free(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { free(p); }
