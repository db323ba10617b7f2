cosim_add_subdirs(protocol transport runtime integration netns)

# The docs cannot go stale (issue 16): scripts/docs-check reruns every command whose output
# README.md and docs/*.md quote (marked with <!-- docs-check ... -->) and fails on a difference.
# Python 3, standard library only. Runs the checks one at a time (DDS runs, 2 cores).
add_test(NAME docs_check
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/docs-check --build ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_check PROPERTIES LABELS docs TIMEOUT 600)
