// How the offline tool asks the C library's allocator to treat large blocks.
//
// The low-rank path allocates and frees matrices of tens of megabytes every ADI step (right-hand
// sides, solutions, workspace inside CHOLMOD). By default glibc serves each such block with a
// fresh mmap and returns it with munmap, so every step touches new pages: each first touch is a
// page fault, and on the virtual machines rigs' CI runs on a fault can cost 16 µs per 4 KiB page
// (measured here: 150 ms to fill a fresh 36 MiB block, 3 ms to refill it). Keeping freed blocks
// in the heap for reuse took rail_79841 from 17 s to 11 s. The peak resident memory is what it
// was (freed blocks are reused, not duplicated); only the return of memory to the operating
// system is deferred to the end of the process, which suits a batch tool.
#pragma once

namespace rtmor {

// Large blocks from the heap, freed memory kept for reuse (glibc: M_MMAP_MAX = 0 and the
// largest trim threshold, 2 GiB). No effect with other C libraries. Call once, early in main().
void keep_freed_memory_for_reuse();

}  // namespace rtmor
