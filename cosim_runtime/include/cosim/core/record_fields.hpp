#pragma once
// Field names and values of each data type, in the order of the CSV columns (after step, t).
// Built from the same X-macros as the structs and the wire conversions.
#include <string>
#include <vector>

#include "cosim/types/wire_types.hpp"

namespace cosim {

template <class T>
struct RecordFields;

// values() and from_values() map a value to and from its fields in CSV order, for code that
// treats every field alike (the channels' bias, noise, quantization and saturation).
#define COSIM_FIELD_NAME(f) #f,
#define COSIM_FIELD_VALUE(f) v.f,
#define COSIM_FIELD_FROM(f) v.f = values.at(i++);
#define COSIM_FIELD_ONE(f) +1
#define COSIM_RECORD_FIELDS(Type, FIELDS)                                                    \
  template <>                                                                                \
  struct RecordFields<Type> {                                                                \
    static constexpr std::size_t count = 0 FIELDS(COSIM_FIELD_ONE);                          \
    static std::vector<std::string> names() { return {FIELDS(COSIM_FIELD_NAME)}; }           \
    static std::vector<double> values(const Type& v) { return {FIELDS(COSIM_FIELD_VALUE)}; } \
    static Type from_values(const std::vector<double>& values) {                             \
      Type v;                                                                                \
      std::size_t i = 0;                                                                     \
      FIELDS(COSIM_FIELD_FROM)                                                               \
      return v;                                                                              \
    }                                                                                        \
  };

// Every type of the list (cosim/types/wire_types.hpp). For a type with a sequence (TendonPlan),
// the fixed fields only: its currents are recorded in long form beside it (recorder_service.cpp)
// and encoded after them (cosim/core/xcdr1.hpp).
#define COSIM_RECORD_DATA_TYPE(Plain, id, idl, FIELDS, kind, shape) \
  COSIM_RECORD_FIELDS(Plain, FIELDS)
COSIM_DATA_TYPES(COSIM_RECORD_DATA_TYPE)
#undef COSIM_RECORD_DATA_TYPE

#undef COSIM_RECORD_FIELDS
#undef COSIM_FIELD_ONE
#undef COSIM_FIELD_FROM
#undef COSIM_FIELD_VALUE
#undef COSIM_FIELD_NAME

}  // namespace cosim
