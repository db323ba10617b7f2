#pragma once
// A cached answer to syscall(SYS_gettid) for the processes that run Fast DDS.
//
// Why: Debian builds libfastrtps 2.9 without NDEBUG, so the reader's WriterProxy checks in
// asserts that it holds its mutex, asking the kernel for the thread id each time
// (`WriterProxy::get_thread_id()` is `syscall(__NR_gettid)`, compiled under
// SHOULD_DEBUG_LINUX). `strace -c` of the Fast DDS loop counted 45 of them per step, and a
// system call costs about 1 us on this virtual machine: the loop ran at 5,900 steps/s, at 7,800
// with the thread id cached (docs/performance.md). A thread's id never changes, so this
// process defines `syscall` itself: SYS_gettid is answered from a per-thread cache, every other
// number goes to the C library's `syscall`. No library does this; it is written here.
//
// The executable's definition takes precedence over the C library's for every shared library
// (ELF symbol interposition), Fast DDS's included. A forked child drops the cache it inherited
// (pthread_atfork), since its thread has another id.
namespace cosim::detail {

// Linking this makes the definition part of the program: the Fast DDS participant calls it, so
// every process that can create one gets the cache. Returns the calling thread's id.
long cached_thread_id();

}  // namespace cosim::detail
