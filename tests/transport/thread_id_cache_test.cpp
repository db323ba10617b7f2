// The Fast DDS processes' cached syscall(SYS_gettid) (src/fastdds/thread_id_cache.hpp): the
// same answer as the kernel's in every thread and in a forked child, and every other system
// call passed on unchanged.
#include "fastdds/thread_id_cache.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace {

long kernel_thread_id() { return ::gettid(); }  // glibc's gettid() does not go through syscall()

TEST(ThreadIdCache, TheProgramsDefinitionIsTheOneSharedLibrariesCall) {
  // What Fast DDS's calls bind to: the first definition in the global scope.
  void* first = dlsym(RTLD_DEFAULT, "syscall");
  void* libc = dlsym(RTLD_NEXT, "syscall");
  ASSERT_NE(first, nullptr);
  EXPECT_NE(first, libc) << "syscall is the C library's: the cache is not in effect";
  Dl_info info{};
  ASSERT_NE(dladdr(first, &info), 0);
  EXPECT_EQ(std::string(info.dli_fname).find("libc.so"), std::string::npos) << info.dli_fname;
}

TEST(ThreadIdCache, EveryThreadGetsItsOwnIdAsTheKernelGivesIt) {
  EXPECT_EQ(syscall(SYS_gettid), kernel_thread_id());
  EXPECT_EQ(syscall(SYS_gettid), kernel_thread_id());  // the cached answer
  EXPECT_EQ(cosim::detail::cached_thread_id(), kernel_thread_id());
  std::vector<long> cached(4), kernel(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < cached.size(); ++i)
    threads.emplace_back([&, i] {
      syscall(SYS_gettid);
      cached[i] = syscall(SYS_gettid);
      kernel[i] = kernel_thread_id();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(cached, kernel);
  const std::set<long> distinct(cached.begin(), cached.end());
  EXPECT_EQ(distinct.size(), cached.size());
  EXPECT_EQ(distinct.count(kernel_thread_id()), 0U);
}

TEST(ThreadIdCache, AForkedChildAnswersWithItsOwnId) {
  const long parent = syscall(SYS_gettid);  // cached in this thread before the fork
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const long id = syscall(SYS_gettid);
    _exit(id == ::gettid() && id == getpid() && id != parent ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the child got its parent's thread id";
}

TEST(ThreadIdCache, OtherSystemCallsArePassedOnWithTheirArgumentsAndErrors) {
  EXPECT_EQ(syscall(SYS_getpid), getpid());
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const char text[] = "abc";
  EXPECT_EQ(syscall(SYS_write, fds[1], text, 3), 3);
  char back[4] = {};
  EXPECT_EQ(read(fds[0], back, 3), 3);
  EXPECT_STREQ(back, "abc");
  close(fds[0]);
  close(fds[1]);
  errno = 0;
  EXPECT_EQ(syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
}

}  // namespace
