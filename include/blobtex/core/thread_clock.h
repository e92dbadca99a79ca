// The CPU time the calling thread has run. Benchmarks compare renders by it: on a shared
// machine a render's wall time grows with whatever else runs (renders of the default scene
// read 0.84-1.15 s of wall time and 0.57-0.64 s of CPU time while a build ran beside them),
// its CPU time much less. A system call on Linux: for a task's total, not per sample.
#pragma once

namespace blobtex {

// Seconds; 0 where the platform has no per-thread CPU clock.
double ThreadCpuSeconds();

}  // namespace blobtex
