#pragma once
// Seeded random streams of a channel. Every stream is seeded from the run's seed and the
// channel's name (plus the stream's purpose), so the same scenario and seed give the same draws
// on every host, vendor and placement, another seed another realisation, and turning one
// impairment on never changes the draws of another (each has its own stream).
// std:: distributions are implementation-defined across standard libraries, so "the same"
// means for one build, which is what comparing recordings needs.
#include <cstdint>
#include <random>
#include <string>

namespace cosim {

inline std::mt19937_64 channel_stream(std::uint64_t run_seed, const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the name
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  auto part = [](std::uint64_t v, int shift) {
    return static_cast<std::seed_seq::result_type>(v >> shift);
  };
  std::seed_seq seq{part(run_seed, 0), part(run_seed, 32), part(h, 0), part(h, 32)};
  return std::mt19937_64(seq);
}

// The stream of one purpose ("jitter", "loss") of participant `name`; the noise stream is the
// bare name's (as it was before the other impairments existed, so noisy recordings keep their
// values).
inline std::mt19937_64 channel_stream(std::uint64_t run_seed, const std::string& name,
                                      const std::string& purpose) {
  return channel_stream(run_seed, name + "/" + purpose);
}

}  // namespace cosim
