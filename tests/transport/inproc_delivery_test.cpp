// The in-process transport's delivery queue (white box): a writer faster than its reader must
// neither grow the queue without bound nor starve the reader. Before, a full KEEP_LAST history
// only marked the oldest queued sample as dropped, so the queue kept one item per write and a
// reader whose writer outpaced the thread received nothing while the backlog lasted (CI saw a
// surviving reader get nothing for 30 s in InprocTransport.NoCallbackAfterAReader...).
#include "inproc/inproc_delivery.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <semaphore>
#include <vector>

#include "inproc/inproc_endpoint.hpp"

namespace cosim::detail {
namespace {

InprocSample sample_of(int value) { return std::make_shared<const int>(value); }

TEST(InprocDelivery, AWriterFasterThanItsReaderQueuesAtMostDepthSamples) {
  constexpr std::int32_t kDepth = 4;
  constexpr int kWrites = 10000;
  std::binary_semaphore first_received{0};
  std::binary_semaphore release{0};
  std::vector<int> received;  // written by the delivery thread only
  std::atomic<bool> blocked_once{false};
  ReaderCallbacks cbs;
  cbs.on_sample = [&](const void* plain) {
    received.push_back(*static_cast<const int*>(plain));
    if (!blocked_once.exchange(true)) {
      first_received.release();
      release.acquire();  // the reader is slow: everything below is written meanwhile
    }
  };
  auto endpoint = std::make_shared<InprocEndpoint>("cosim/stream", cbs);
  auto delivery = std::make_shared<InprocDelivery>();
  delivery->post_sample(endpoint, 1, sample_of(0), kDepth);
  first_received.acquire();
  for (int k = 1; k <= kWrites; ++k) delivery->post_sample(endpoint, 1, sample_of(k), kDepth);
  EXPECT_LE(delivery->queued(), static_cast<std::size_t>(kDepth));
  release.release();
  while (delivery->queued() > 0) std::this_thread::yield();
  endpoint->close();  // waits for the last callback in flight
  // The first sample, then the newest `depth` ones in order, as a DDS KEEP_LAST reader gets.
  EXPECT_EQ(received, (std::vector<int>{0, kWrites - 3, kWrites - 2, kWrites - 1, kWrites}));
}

}  // namespace
}  // namespace cosim::detail
