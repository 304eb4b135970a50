// Allocator settings for runs with large sparse factorisations (docs/solid-speed.md).
//
// glibc serves every allocation above its mmap threshold (at most 32 MiB by default)
// with a fresh mmap and gives it back on free, so a sparse Cholesky factorisation, which
// allocates and frees large work arrays, pays a page fault on every first touch again
// and again: at 10^5 solid particles 13 s of system time out of 36 s. Raising the
// threshold (1 GiB) and the trim threshold keeps those blocks in the heap for reuse:
// the 10^5 static solve drops from 22.6 s to 14.4 s wall (2 threads), at a higher peak
// RSS (3.0 instead of 2.6 GiB).
//
// It also reserves the first GiB of the heap (address space only) and advises transparent
// huge pages for it (madvise MADV_HUGEPAGE; the machines' kernels run THP in "madvise"
// mode). On the 2-core CI VM a 4 KiB page fault costs about 11 us, so first touches
// dominated small solves: the cantilever at 4257 particles (assembly + factorisation +
// solve) takes 0.24-0.28 s with 4 KiB pages and about 0.10 s with huge pages. Set
// MPSFSI_NO_HUGEPAGES to leave the heap alone. Call once at the start of main(); a no-op
// where the C library is not glibc.
#pragma once

namespace mpsfsi {

void tune_allocator_for_large_arrays();

}  // namespace mpsfsi
