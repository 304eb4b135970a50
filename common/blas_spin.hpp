// How long the BLAS's idle worker threads spin (docs/solid-speed.md, session 18).
//
// Debian's OpenBLAS (pthreads build) keeps each worker thread busy in sched_yield for
// 2^28 cycles (about 0.1 s) after every threaded call before it sleeps, and once after
// the library starts. On a 2-core machine that spinner takes a core from the OpenMP
// threads that run next: bench_solid_static made 1.45 million sched_yield calls in 3.7 s.
// OpenBLAS reads the spin from OPENBLAS_THREAD_TIMEOUT (2^value cycles, 4 to 30) when it
// loads, before main().
//
// shorten_blas_thread_spin() sets OPENBLAS_THREAD_TIMEOUT=4 (the shortest, 16 cycles: the
// workers sleep on a condition variable right after their work) unless the user has set
// it or GOTO_THREAD_TIMEOUT, has OpenBLAS read its environment again
// (openblas_read_env) and stops its workers (blas_thread_shutdown_), which OpenBLAS
// starts again, with the new spin, at its next threaded call. Measured (alternated runs
// of bench_solid_static): the literal cantilever 0.067-0.088 s against 0.103-0.132 s, the
// 1e5 solid 2.95-4.37 s against 3.47-6.0 s; the fluid benchmark makes no threaded BLAS
// calls. Returns whether it changed the spin: false where the process's BLAS is not
// OpenBLAS (the symbols are weak) or the user chose the timeout. Call once at the start
// of main(), before any thread calls the BLAS.
#pragma once

namespace mpsfsi {

bool shorten_blas_thread_spin();

}  // namespace mpsfsi
