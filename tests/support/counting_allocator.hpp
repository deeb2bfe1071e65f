// A counting global allocator for the no-allocation tests (float/'s hot
// path, motion/'s control cycle). counting_allocator.cpp replaces the global
// operator new and delete for the whole test program it is linked into; the
// replacement only counts and forwards to malloc/free (aligned forms to
// aligned_alloc/free), so every other test behaves as with the default
// allocator.
#pragma once

#include <cstddef>

namespace gur_test {
/// Allocations since the program started.
std::size_t allocations() noexcept;
}  // namespace gur_test
