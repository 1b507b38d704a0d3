// Large allocations on transparent huge pages, for the programs this file is linked into
// (castbench, castbench_speed, castbench_tests); the libraries do not depend on it.
//
// Every fresh 4 KiB page a process touches costs a page fault, and on a virtual machine a
// fault costs far more than on bare metal: here about 9 us, so zeroing the 31 MB of doubles of
// a 1.29 M-point cloud took 70 ms, and `detect-holes` on a 5.15 M-point scan took 388,000
// faults, about 3 s of its 8.4 s. Linux backs an anonymous mapping with 2 MiB pages when the
// mapping asks for them (madvise MADV_HUGEPAGE) and the system's
// /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or "always"; one fault then serves
// 512 pages. glibc's malloc asks only when told at process start (GLIBC_TUNABLES
// glibc.malloc.hugetlb=1), which a user running castbench would have to know.
//
// So the global operator new and delete are replaced: a request of at least 4 MiB gets a
// mapping of its own, starting on a 2 MiB boundary and marked MADV_HUGEPAGE, and is unmapped
// on delete; smaller ones go to malloc as before. Each block carries a 16-byte header, just
// before it, saying which. Where
// transparent huge pages are off, the advice is ignored and the mapping behaves like glibc's
// own for large blocks. The aligned forms (std::align_val_t) are left to the library.
//
// Not compiled under AddressSanitizer or ThreadSanitizer, which replace new and delete
// themselves.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHeader = 16;                   // keeps the default new alignment (16)
constexpr std::size_t kLarge = std::size_t{4} << 20;  // 4 MiB and up: a mapping of its own
constexpr std::size_t kHuge = std::size_t{2} << 20;   // the huge page
constexpr std::uint64_t kMallocBlock = 0x6d616c6c6f63cb01ULL, kMappedBlock = 0x6d6d61707065cb02ULL;

struct Header {
  std::uint64_t length;  // mapped blocks: the mapping's length (the header page and the body)
  std::uint64_t kind;
};
static_assert(sizeof(Header) == kHeader);

// The block starts on a huge page, and its header sits at the end of the one small page kept
// mapped before it: a request of exactly 2^k MiB (a vector's doubled capacity) spills into no
// extra huge page.
constexpr std::size_t kPage = 4096;

void* Mapped(std::size_t n) {
  if (n > SIZE_MAX / 2) return nullptr;
  const std::size_t body = (n + kHuge - 1) / kHuge * kHuge;
  const std::size_t length = kPage + body + kHuge;  // room for the header page and alignment
  void* m = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) return nullptr;
  const auto base = reinterpret_cast<std::uintptr_t>(m);
  const std::uintptr_t start = (base + kPage + kHuge - 1) & ~(kHuge - 1), end = start + body;
  if (start - kPage > base) munmap(m, start - kPage - base);
  if (base + length > end) munmap(reinterpret_cast<void*>(end), base + length - end);
  madvise(reinterpret_cast<void*>(start), body, MADV_HUGEPAGE);  // a hint; ignored if THP is off
  auto* h = reinterpret_cast<Header*>(start - kHeader);
  h->length = kPage + body;
  h->kind = kMappedBlock;
  return reinterpret_cast<void*>(start);
}

void* Small(std::size_t n) {
  if (n > static_cast<std::size_t>(PTRDIFF_MAX) - kHeader) return nullptr;
  auto* h = static_cast<Header*>(std::malloc(n + kHeader));
  if (h == nullptr) return nullptr;
  h->length = 0;
  h->kind = kMallocBlock;
  return reinterpret_cast<char*>(h) + kHeader;
}

void* Allocate(std::size_t n) {
  if (n == 0) n = 1;
  for (;;) {
    void* p = n >= kLarge ? Mapped(n) : nullptr;
    if (p == nullptr) p = Small(n);  // also when a mapping is refused
    if (p != nullptr) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void Release(void* p) noexcept {
  if (p == nullptr) return;
  auto* h = reinterpret_cast<Header*>(static_cast<char*>(p) - kHeader);
  if (h->kind == kMappedBlock)
    munmap(static_cast<char*>(p) - kPage, h->length);
  else
    std::free(h);
}

}  // namespace

void* operator new(std::size_t n) { return Allocate(n); }
void* operator new[](std::size_t n) { return Allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return Allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { Release(p); }
void operator delete[](void* p) noexcept { Release(p); }
void operator delete(void* p, std::size_t) noexcept { Release(p); }
void operator delete[](void* p, std::size_t) noexcept { Release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { Release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { Release(p); }

#endif
