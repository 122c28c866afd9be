// advise_huge_pages: large blocks that are written all over right after allocation (images, GLB buffers).
#pragma once

#include <cstddef>

namespace relievo {

/// Asks the kernel to back the whole 2 MiB pages within [data, data + bytes) with transparent huge pages.
/// A fresh block written all over costs a page fault per 4 KiB page; huge pages take 512 times fewer
/// (tools/bench/README.md has what that is worth).
/// No-op where huge pages are unavailable and for blocks too small to hold a whole one.
void advise_huge_pages(const void* data, size_t bytes);

}  // namespace relievo
