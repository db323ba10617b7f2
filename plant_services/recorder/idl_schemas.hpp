#pragma once
// The omgidl schema of each data type (MCAP registry, "omgidl" schema encoding): the
// globally scoped type name and the self-contained IDL text of the file that defines it,
// generated at build time from idl/ (embed_idl.cmake).
#include <string>
#include <string_view>

#include "cosim/transport/transport.hpp"

namespace cosim::recording {

struct IdlSchema {
  std::string name;       // e.g. cosim::wire::CmgState
  std::string_view text;  // the preprocessed idl/cmg.idl
};

// Throws std::logic_error for a type id that is not a data type.
IdlSchema idl_schema(TypeId type);

}  // namespace cosim::recording
