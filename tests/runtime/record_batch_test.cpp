// Record batches (cosim/core/record_batch.hpp): a participant's recorded samples reach the
// recorder as XCDR1 bytes inside one hex text, and must come out as the very samples that were
// written, bit for bit, for every data type (the recordings are byte-identical to those made
// from the data topics: the integration tests compare them across vendors and placements).
#include "cosim/core/record_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cosim/core/data_type_dispatch.hpp"
#include "cosim/core/service_catalog.hpp"

namespace cosim {
namespace {

// Field values that a lossy path would change: a subnormal, signed zero, extremes, thirds.
template <class T>
Stamped<T> awkward_sample(StepIndex step) {
  std::vector<double> v;
  const double pool[] = {1.0 / 3.0,
                         -0.0,
                         std::numeric_limits<double>::denorm_min(),
                         -std::numeric_limits<double>::max(),
                         6.02214076e23,
                         -2.0 / 7.0};
  for (std::size_t i = 0; i < RecordFields<T>::count; ++i) v.push_back(pool[i % 6] * (1.0 + i));
  Stamped<T> s;
  s.header = SampleHeader{step, "controller_b", true, -1'250'000, 2, 3, step + 7, true};
  s.value = RecordFields<T>::from_values(v);
  if constexpr (std::is_same_v<T, TendonPlan>) s.value.currents = {0.1, -0.0, 1e-300, 4.5};
  return s;
}

template <class T>
void expect_same(const Stamped<T>& a, const Stamped<T>& b) {
  EXPECT_EQ(a.header.step, b.header.step);
  EXPECT_EQ(a.header.source, b.header.source);
  EXPECT_EQ(a.header.shadow, b.header.shadow);
  EXPECT_EQ(a.header.offset_ns, b.header.offset_ns);
  EXPECT_EQ(a.header.part, b.header.part);
  EXPECT_EQ(a.header.parts, b.header.parts);
  EXPECT_EQ(a.header.next_step, b.header.next_step);
  EXPECT_EQ(a.header.promise_only, b.header.promise_only);
  // Bit for bit (-0.0 == 0.0 would pass a value comparison).
  EXPECT_EQ(cdr::encode(a), cdr::encode(b));
  EXPECT_TRUE(std::signbit(RecordFields<T>::values(b.value).at(1)));
}

TEST(RecordBatch, EverySampleOfEveryDataTypeComesBackBitForBit) {
  const std::vector<TypeId> data_types = {
#define COSIM_DATA_TYPE_ID_OF(Plain, id, idl, FIELDS, kind, shape) TypeId::id,
      COSIM_DATA_TYPES(COSIM_DATA_TYPE_ID_OF)
#undef COSIM_DATA_TYPE_ID_OF
  };
  for (TypeId type : data_types) {
    with_data_type(type, [&](auto tag) {
      using T = decltype(tag);
      SCOPED_TRACE(type_name(type));
      RecordBatchBuilder batch;
      const Stamped<T> first = awkward_sample<T>(41), second = awkward_sample<T>(42);
      batch.add("state", first);
      batch.add("a_port_name_of_some_length", second);
      std::vector<std::string> ports;
      std::vector<Stamped<T>> got;
      for_each_record_entry(batch.take(),
                            [&](const std::string& port, const std::uint8_t* data, std::size_t n) {
                              ports.push_back(port);
                              got.push_back(cdr::decode<T>(data, n));
                            });
      EXPECT_EQ(ports, (std::vector<std::string>{"state", "a_port_name_of_some_length"}));
      ASSERT_EQ(got.size(), 2u);
      expect_same(first, got[0]);
      expect_same(second, got[1]);
      EXPECT_TRUE(batch.empty()) << "take() empties the builder";
    });
  }
}

TEST(RecordBatch, ABatchCutShortOrNotHexIsRefusedNamingWhy) {
  RecordBatchBuilder batch;
  batch.add("state", awkward_sample<CmgState>(0));
  const std::string entries = batch.take();
  const auto each = [](const std::string& text) {
    for_each_record_entry(text, [](const std::string&, const std::uint8_t*, std::size_t) {});
  };
  EXPECT_NO_THROW(each(entries));
  EXPECT_NO_THROW(each("")) << "an empty batch has no entries";
  try {
    each(entries.substr(0, entries.size() - 2));
    FAIL() << "a sample cut short was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "record batch: the sample of port 'state' is cut short");
  }
  try {
    each(entries.substr(0, 8));
    FAIL() << "an entry cut short was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "record batch: an entry is cut short");
  }
  EXPECT_THROW(each("0g"), std::invalid_argument);
  EXPECT_THROW(each("abc"), std::invalid_argument);
}

TEST(RecordBatch, TakeBeforeAFailedStepKeepsOnlyTheEarlierStepsInOrder) {
  // A participant that fails at step 42 sends what it wrote of steps 40 and 41 only: its
  // outputs of 42 never complete a recorded row (participant_runtime.cpp, fail_locked).
  RecordBatchBuilder batch;
  batch.add("state", awkward_sample<CmgState>(40));
  batch.add("saturation", awkward_sample<CmgCommand>(41));
  batch.add("state", awkward_sample<CmgState>(42));
  batch.add("state", awkward_sample<CmgState>(41));  // a late part of 41, after 42's
  std::vector<std::pair<std::string, StepIndex>> got;
  for_each_record_entry(
      batch.take_before(42), [&](const std::string& port, const std::uint8_t* data, std::size_t n) {
        const StepIndex step = port == "state" ? cdr::decode<CmgState>(data, n).header.step
                                               : cdr::decode<CmgCommand>(data, n).header.step;
        got.emplace_back(port, step);
      });
  EXPECT_EQ(got, (std::vector<std::pair<std::string, StepIndex>>{
                     {"state", 40}, {"saturation", 41}, {"state", 41}}));
  EXPECT_TRUE(batch.empty());
  batch.add("state", awkward_sample<CmgState>(43));
  EXPECT_EQ(batch.take_before(43), "") << "nothing of the failed step itself";
  EXPECT_TRUE(batch.empty());
}

TEST(RecordBatch, DecodingBytesThatEndTooSoonThrows) {
  const auto bytes = cdr::encode(awkward_sample<CmgState>(3));
  EXPECT_THROW(cdr::decode<CmgState>(bytes.data(), bytes.size() - 8), std::invalid_argument);
  EXPECT_THROW(cdr::decode<CmgState>(bytes.data(), 3), std::invalid_argument);
}

}  // namespace
}  // namespace cosim
