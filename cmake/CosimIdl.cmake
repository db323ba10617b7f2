# Build-time IDL compilation for both DDS vendors. Nothing generated is committed: the
# generators run into the build tree, and each custom command DEPENDS on every IDL file of the
# set (they include each other), so editing any IDL regenerates both vendors' code.
#
# The two vendors get separate output directories because both emit <name>.h. The include
# directory exported is the parent of OUTDIR, so code says "fastdds/cmg.h" or "cyclone/cmg.h"
# and a translation unit may see both without ambiguity.

find_program(COSIM_FASTDDSGEN fastddsgen REQUIRED)
find_program(COSIM_IDLC idlc REQUIRED)

# Generated code is not ours to fix: relaxed flags, and no -Werror from cosim_warnings.
set(COSIM_GENERATED_CODE_FLAGS -w)

# cosim_idl_fastdds(TARGET t OUTDIR dir IDLS a.idl b.idl ...)
# C++ type support from fastddsgen, without -typeobject: Cyclone 0.10 rejects the type
# information Fast DDS would derive from it, and nothing would match.
function(cosim_idl_fastdds)
  cmake_parse_arguments(A "" "TARGET;OUTDIR" "IDLS" ${ARGN})
  set(outputs)
  foreach(idl ${A_IDLS})
    get_filename_component(name ${idl} NAME_WE)
    list(APPEND outputs ${A_OUTDIR}/${name}.h ${A_OUTDIR}/${name}.cxx
         ${A_OUTDIR}/${name}PubSubTypes.h ${A_OUTDIR}/${name}PubSubTypes.cxx)
  endforeach()
  list(JOIN A_IDLS " " idl_list)
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${A_OUTDIR}
    COMMAND ${COSIM_FASTDDSGEN} -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${A_OUTDIR} ${A_IDLS}
    DEPENDS ${A_IDLS}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "fastddsgen: ${idl_list}"
    VERBATIM)
  add_library(${A_TARGET} STATIC ${outputs})
  get_filename_component(include_root ${A_OUTDIR} DIRECTORY)
  target_include_directories(${A_TARGET} SYSTEM PUBLIC ${include_root})
  target_compile_options(${A_TARGET} PRIVATE ${COSIM_GENERATED_CODE_FLAGS})
  target_link_libraries(${A_TARGET} PUBLIC fastrtps fastcdr)
endfunction()

# cosim_idl_cyclone(TARGET t OUTDIR dir IDLS a.idl b.idl ...)
# C type support from idlc, one invocation per file (idlc takes a single input).
function(cosim_idl_cyclone)
  cmake_parse_arguments(A "" "TARGET;OUTDIR" "IDLS" ${ARGN})
  set(sources)
  foreach(idl ${A_IDLS})
    get_filename_component(name ${idl} NAME_WE)
    set(out ${A_OUTDIR}/${name}.h ${A_OUTDIR}/${name}.c)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${A_OUTDIR}
      COMMAND ${COSIM_IDLC} -I ${CMAKE_CURRENT_SOURCE_DIR} -o ${A_OUTDIR} ${idl}
      DEPENDS ${A_IDLS}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
      COMMENT "idlc: ${idl}"
      VERBATIM)
    list(APPEND sources ${out})
  endforeach()
  add_library(${A_TARGET} STATIC ${sources})
  get_filename_component(include_root ${A_OUTDIR} DIRECTORY)
  target_include_directories(${A_TARGET} SYSTEM PUBLIC ${include_root})
  target_compile_options(${A_TARGET} PRIVATE ${COSIM_GENERATED_CODE_FLAGS})
  target_link_libraries(${A_TARGET} PUBLIC CycloneDDS::ddsc)
endfunction()
