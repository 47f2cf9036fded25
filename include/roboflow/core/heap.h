// Giving the heap's free pages back to the kernel between the phases of a run.
#pragma once

namespace roboflow::core {

// Returns to the kernel the whole pages of memory that is free in the
// process's heap (glibc's malloc_trim(0)): memory freed in the middle of the
// heap stays resident, and the worker's peak memory (batch's max_rss_mb)
// counts it. Called after the phases that allocate much and free it all
// (perception of a frame, the trace images of a transition), so that the
// next phase's own allocations do not add to what the last left behind.
// What is given back is mapped again, zeroed, when it is reused: with the
// two calls a job's own time grows by ~8 % (the pages of the pictures'
// render are faulted in again at every transition); contents of live memory
// are untouched.
void ReturnFreeHeapPages();

}  // namespace roboflow::core
