// cosim_pingpong: DDS round trip between two processes, for any pair of vendors.
//
//   cosim_pingpong --ping-dds fast|cyclone --echo-dds fast|cyclone [--count N] [--warmup W]
//                  [--size BYTES]
//
// The pinger spawns itself as the echo process (--echo), shakes hands (the first ping is
// re-sent until an echo comes back: matched status alone does not mean samples get through),
// then sends one ping at a time, the next one from the listener that received the reply.
// Prints one JSON object on stdout. The echo exits on the stop sentinel or when its parent dies.
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "cosim/transport/transport.hpp"
#include "round_trip_summary.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kHandshakeSeq = 0;
constexpr std::uint64_t kStopSeq = std::numeric_limits<std::uint64_t>::max();
constexpr const char* kPingTopic = "cosim/pingpong/ping";
constexpr const char* kPongTopic = "cosim/pingpong/pong";

cosim::TopicQos pingpong_qos() {
  cosim::TopicQos qos;
  qos.depth = 8;
  return qos;
}

// The fixed fields of a Ping (seq, sent_ns, payload): the smallest --size.
constexpr std::size_t kFixedPingBytes = 64;
constexpr std::size_t kMaxPingBytes = 1 << 20;

// `size` bytes of sample content: the fixed fields and size - 64 characters of padding (the
// serialized sample adds the string's 4-byte length and its terminating NUL).
cosim::Ping make_ping(std::uint64_t seq, std::size_t size) {
  cosim::Ping p;
  if (size > kFixedPingBytes) p.padding.assign(size - kFixedPingBytes, 'p');
  p.seq = seq;
  p.sent_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                  std::chrono::system_clock::now().time_since_epoch())
                  .count();
  for (std::size_t i = 0; i < p.payload.size(); ++i) p.payload[i] = static_cast<std::uint8_t>(i);
  return p;
}

// ---- echo side --------------------------------------------------------------------------

int run_echo(cosim::Vendor vendor, const std::string& partition, pid_t parent) {
  // Die with the pinger, whatever happens to it (the check closes the race with its exit).
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (parent > 0 && getppid() != parent) return 1;

  auto transport = cosim::make_transport(vendor, {partition, 0, "", {}});
  auto pong = cosim::make_writer<cosim::Ping>(*transport, kPongTopic, pingpong_qos());
  std::mutex mutex;
  std::condition_variable cv;
  bool stop = false;
  auto ping = cosim::make_reader<cosim::Ping>(*transport, kPingTopic, pingpong_qos(),
                                              [&](const cosim::Ping& p) {
                                                pong.write(p);
                                                if (p.seq == kStopSeq) {
                                                  std::lock_guard lock(mutex);
                                                  stop = true;
                                                  cv.notify_all();
                                                }
                                              });
  std::unique_lock lock(mutex);
  cv.wait(lock, [&] { return stop; });
  return 0;
}

// ---- ping side --------------------------------------------------------------------------

pid_t spawn_echo(cosim::Vendor vendor, const std::string& partition) {
  const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string parent = std::to_string(getpid());
  std::vector<std::string> args = {
      exe,           "--echo",  "--echo-dds",   cosim::to_string(vendor),
      "--partition", partition, "--parent-pid", parent};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot spawn the echo process");
  }
  return pid;
}

// Waits for the echo to exit on its own, then makes sure it does.
void reap(pid_t pid) {
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < deadline) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return;
    usleep(10'000);
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
}

// Listener-driven ping loop: the reply's callback sends the next ping.
class Pinger {
 public:
  Pinger(cosim::Transport& t, int warmup, int count, std::size_t size)
      : warmup_(warmup), total_(static_cast<std::uint64_t>(warmup + count)), size_(size) {
    ping_ = cosim::make_writer<cosim::Ping>(t, kPingTopic, pingpong_qos());
    pong_ = cosim::make_reader<cosim::Ping>(t, kPongTopic, pingpong_qos(),
                                            [this](const cosim::Ping& p) { on_pong(p); });
    rtt_us_.reserve(static_cast<std::size_t>(count));
  }

  // Re-sends `seq` until its echo arrives (or the timeout passes).
  bool exchange_until_echoed(std::uint64_t seq, std::chrono::seconds timeout) {
    const auto deadline = Clock::now() + timeout;
    std::unique_lock lock(mutex_);
    awaited_ = seq;
    echoed_ = false;
    while (Clock::now() < deadline) {
      lock.unlock();
      // Matching first (a write before it is lost anyway), then the echo proves the path.
      if (ping_.matched_readers() > 0 && pong_.matched_writers() > 0)
        ping_.write(make_ping(seq, size_));
      lock.lock();
      if (cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return echoed_; })) {
        return true;
      }
    }
    return false;
  }

  bool measure(std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    expected_ = 1;
    finished_ = false;
    sent_at_ = Clock::now();
    lock.unlock();
    ping_.write(make_ping(1, size_));
    lock.lock();
    return cv_.wait_for(lock, timeout, [&] { return finished_; });
  }

  const std::vector<double>& rtt_us() const { return rtt_us_; }
  int mismatched() const { return mismatched_; }

 private:
  void on_pong(const cosim::Ping& p) {
    const auto now = Clock::now();
    std::unique_lock lock(mutex_);
    if (p.seq == awaited_ && (p.seq == kHandshakeSeq || p.seq == kStopSeq)) {
      echoed_ = true;
      cv_.notify_all();
      return;
    }
    if (finished_ || p.seq != expected_) return;  // late handshake echoes, duplicates
    // The echo sends back what it got: a sample cut short on the way would show here.
    if (p.padding.size() + kFixedPingBytes != std::max(size_, kFixedPingBytes)) ++mismatched_;
    if (p.seq > static_cast<std::uint64_t>(warmup_)) {
      rtt_us_.push_back(std::chrono::duration<double, std::micro>(now - sent_at_).count());
    }
    if (p.seq == total_) {
      finished_ = true;
      cv_.notify_all();
      return;
    }
    expected_ = p.seq + 1;
    sent_at_ = Clock::now();
    const auto next = make_ping(expected_, size_);
    lock.unlock();
    ping_.write(next);
  }

  const int warmup_;
  const std::uint64_t total_;
  const std::size_t size_;
  cosim::Writer<cosim::Ping> ping_;
  cosim::Reader<cosim::Ping> pong_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t awaited_ = kHandshakeSeq;
  bool echoed_ = false;
  std::uint64_t expected_ = 0;
  bool finished_ = false;
  Clock::time_point sent_at_;
  std::vector<double> rtt_us_;
  int mismatched_ = 0;  // echoes whose size differs from what was sent
};

std::string random_partition() {
  std::random_device rd;
  return "pingpong-" + std::to_string(getpid()) + "-" + std::to_string(rd());
}

// `spawn`: start the echo here; otherwise it was started elsewhere (another host, by `cosim
// latency`) with `--echo --partition P`. `samples`: a file for every measured round trip's
// half, as `delay_us` rows (the format of a channel's `jitter: {distribution: empirical}`).
int run_ping(cosim::Vendor ping_vendor, cosim::Vendor echo_vendor, int count, int warmup,
             std::size_t size, std::string partition, bool spawn, const std::string& samples) {
  if (partition.empty()) partition = random_partition();
  const pid_t echo = spawn ? spawn_echo(echo_vendor, partition) : 0;
  int rc = 1;
  try {
    auto transport = cosim::make_transport(ping_vendor, {partition, 0, "", {}});
    std::vector<double> rtt;
    int mismatched = 0;
    {
      Pinger pinger(*transport, warmup, count, size);
      if (!pinger.exchange_until_echoed(kHandshakeSeq, std::chrono::seconds(30))) {
        throw std::runtime_error("no echo within 30 s (discovery failed?)");
      }
      if (!pinger.measure(std::chrono::seconds(120))) {
        throw std::runtime_error("ping loop stalled (a sample was lost for good?)");
      }
      pinger.exchange_until_echoed(kStopSeq, std::chrono::seconds(2));
      rtt = pinger.rtt_us();
      mismatched = pinger.mismatched();
    }
    if (!samples.empty()) {
      std::ofstream out(samples);
      out << "# one-way latency = round trip / 2 (the two hosts' clocks are not compared), " << size
          << "-byte samples\n"
          << "delay_us\n";
      for (double r : rtt) out << r / 2.0 << "\n";
      if (!out) throw std::runtime_error("cannot write " + samples);
    }
    nlohmann::json j = cosim::tools::round_trip_summary(std::move(rtt));
    j["ping_vendor"] = cosim::to_string(ping_vendor);
    j["echo_vendor"] = cosim::to_string(echo_vendor);
    j["size_bytes"] = size;
    j["mismatched"] = mismatched;
    std::cout << j.dump() << std::endl;
    rc = 0;
  } catch (const std::exception& e) {
    std::cerr << "cosim_pingpong: " << e.what() << "\n";
  }
  if (echo > 0) reap(echo);
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "DDS round trip of a Ping sample (64 bytes, or --size) between two processes, any "
      "pair of vendors"};
  std::string ping_dds = "cyclone";
  std::string echo_dds = "cyclone";
  int count = 2000;
  int warmup = 200;
  std::size_t size = kFixedPingBytes;
  std::string partition;
  bool echo = false;
  pid_t parent_pid = 0;
  const std::vector<std::string> vendors = {"fast", "cyclone"};
  app.add_option("--ping-dds", ping_dds, "vendor of the pinging process")
      ->check(CLI::IsMember(vendors))
      ->capture_default_str();
  app.add_option("--echo-dds", echo_dds, "vendor of the echo process")
      ->check(CLI::IsMember(vendors))
      ->capture_default_str();
  app.add_option("--count", count, "measured round trips")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--warmup", warmup, "round trips before measuring")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--size", size, "bytes of sample content (64 = the fixed fields; up to 1 MiB)")
      ->check(CLI::Range(kFixedPingBytes, kMaxPingBytes))
      ->capture_default_str();
  app.add_option("--partition", partition, "DDS partition (default: unique per run)");
  bool no_spawn = false;
  std::string samples;
  app.add_flag("--no-spawn", no_spawn,
               "the echo runs elsewhere (started with --echo --partition P)");
  app.add_option("--samples", samples, "write every round trip / 2 to FILE (delay_us rows)");
  app.add_flag("--echo", echo, "run as the echo process (spawned by the pinger)")->group("");
  app.add_option("--parent-pid", parent_pid, "pid of the pinger (echo only)")->group("");
  CLI11_PARSE(app, argc, argv);

  try {
    if (echo) return run_echo(cosim::parse_vendor(echo_dds), partition, parent_pid);
    if (no_spawn && partition.empty())
      throw std::invalid_argument("--no-spawn needs the echo's --partition");
    return run_ping(cosim::parse_vendor(ping_dds), cosim::parse_vendor(echo_dds), count, warmup,
                    size, partition, !no_spawn, samples);
  } catch (const std::exception& e) {
    std::cerr << "cosim_pingpong: " << e.what() << "\n";
    return 1;
  }
}
