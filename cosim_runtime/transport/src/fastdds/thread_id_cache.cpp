#include "fastdds/thread_id_cache.hpp"

#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdarg>

namespace cosim::detail {
namespace {

thread_local long t_thread_id = 0;  // 0 = not asked yet (no thread has id 0)

// The C library's syscall, found past this program's own definition.
using SyscallFn = long (*)(long, ...);
SyscallFn c_library_syscall() {
  static const SyscallFn fn = reinterpret_cast<SyscallFn>(dlsym(RTLD_NEXT, "syscall"));
  return fn;
}

// At start: the forking thread's cache is copied into a child, whose thread has another id;
// and the C library's syscall is looked up before any thread (or signal handler) needs it.
[[maybe_unused]] const bool g_set_up = [] {
  pthread_atfork(nullptr, nullptr, [] { t_thread_id = 0; });
  c_library_syscall();
  return true;
}();

}  // namespace

long cached_thread_id() {
  if (t_thread_id == 0) t_thread_id = ::gettid();  // glibc's gettid(): the system call itself
  return t_thread_id;
}

}  // namespace cosim::detail

// See thread_id_cache.hpp. The arguments are passed on as the C library's syscall takes them:
// six machine words, whatever the call uses (the x86-64 and AArch64 system call conventions).
extern "C" long syscall(long number, ...) noexcept {
  if (number == SYS_gettid) return cosim::detail::cached_thread_id();
  va_list args;
  va_start(args, number);
  long a[6];
  for (long& x : a) x = va_arg(args, long);
  va_end(args);
  return cosim::detail::c_library_syscall()(number, a[0], a[1], a[2], a[3], a[4], a[5]);
}
