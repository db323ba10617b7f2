#pragma once
// Field names and values of each data type, in the order of the CSV columns (after step, t).
// Built from the same X-macros as the structs and the wire conversions. For a type with a
// sequence (TendonPlan), the fields before it.
#include <string>
#include <vector>

#include "cosim/types/channel_types.hpp"
#include "cosim/types/cmg_types.hpp"
#include "cosim/types/tendon_types.hpp"

namespace cosim {

template <class T>
struct RecordFields;

// values() and from_values() map a value to and from its fields in CSV order, for code that
// treats every field alike (the channels' bias, noise, quantization and saturation).
#define COSIM_FIELD_NAME(f) #f,
#define COSIM_FIELD_VALUE(f) v.f,
#define COSIM_FIELD_FROM(f) v.f = values.at(i++);
#define COSIM_RECORD_FIELDS(Type, FIELDS)                                                    \
  template <>                                                                                \
  struct RecordFields<Type> {                                                                \
    static std::vector<std::string> names() { return {FIELDS(COSIM_FIELD_NAME)}; }           \
    static std::vector<double> values(const Type& v) { return {FIELDS(COSIM_FIELD_VALUE)}; } \
    static Type from_values(const std::vector<double>& values) {                             \
      Type v;                                                                                \
      std::size_t i = 0;                                                                     \
      FIELDS(COSIM_FIELD_FROM)                                                               \
      return v;                                                                              \
    }                                                                                        \
  };

COSIM_RECORD_FIELDS(CmgState, COSIM_CMG_STATE_FIELDS)
COSIM_RECORD_FIELDS(CmgMeasurement, COSIM_CMG_STATE_FIELDS)
COSIM_RECORD_FIELDS(CmgCommand, COSIM_CMG_COMMAND_FIELDS)
COSIM_RECORD_FIELDS(CmgDisturbance, COSIM_CMG_DISTURBANCE_FIELDS)
COSIM_RECORD_FIELDS(CmgSaturationFlags, COSIM_CMG_SATURATION_FIELDS)
COSIM_RECORD_FIELDS(TendonArmState, COSIM_TENDON_STATE_FIELDS)
COSIM_RECORD_FIELDS(TendonArmCommand, COSIM_TENDON_COMMAND_FIELDS)
COSIM_RECORD_FIELDS(TendonArmOutputs, COSIM_TENDON_OUTPUT_FIELDS)
COSIM_RECORD_FIELDS(ChannelDraw, COSIM_CHANNEL_DRAW_FIELDS)
COSIM_RECORD_FIELDS(TendonTarget, COSIM_TENDON_TARGET_FIELDS)
// The plan's fixed fields only: its currents are a sequence, recorded in long form beside it
// (recorder_service.cpp) and encoded after them (cdr_encoding.hpp).
COSIM_RECORD_FIELDS(TendonPlan, COSIM_TENDON_PLAN_FIXED_FIELDS)

#undef COSIM_RECORD_FIELDS
#undef COSIM_FIELD_FROM
#undef COSIM_FIELD_VALUE
#undef COSIM_FIELD_NAME

}  // namespace cosim
