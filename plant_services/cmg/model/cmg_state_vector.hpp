#pragma once
// CmgState <-> std::array<double, 10> in the report's x1..x10 order (eq. 22), for integrators
// and linear algebra. Units are the report's (rad, rad/s).

#include <array>
#include <cstddef>

#include "cosim/types/cmg_types.hpp"

namespace cosim {

inline constexpr std::size_t kCmgStateSize = 10;
using CmgStateVector = std::array<double, kCmgStateSize>;

// Index i holds x_{i+1}; the X-macro field order of CmgState is exactly x1..x10.
inline CmgStateVector to_vector(const CmgState& s) {
  CmgStateVector v{};
  std::size_t i = 0;
#define COSIM_STORE_FIELD(name) v[i++] = s.name;
  COSIM_CMG_STATE_FIELDS(COSIM_STORE_FIELD)
#undef COSIM_STORE_FIELD
  return v;
}

inline CmgState to_cmg_state(const CmgStateVector& v) {
  CmgState s;
  std::size_t i = 0;
#define COSIM_LOAD_FIELD(name) s.name = v[i++];
  COSIM_CMG_STATE_FIELDS(COSIM_LOAD_FIELD)
#undef COSIM_LOAD_FIELD
  return s;
}

// The same, from/to a raw array of kCmgStateSize doubles (the integrator's callback view).
inline CmgState to_cmg_state(const double* x) {
  CmgStateVector v{};
  for (std::size_t i = 0; i < kCmgStateSize; ++i) v[i] = x[i];
  return to_cmg_state(v);
}

inline void store(const CmgState& s, double* x) {
  const CmgStateVector v = to_vector(s);
  for (std::size_t i = 0; i < kCmgStateSize; ++i) x[i] = v[i];
}

}  // namespace cosim
