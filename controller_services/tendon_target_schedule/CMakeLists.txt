# Set-point commands at given times (issue 18): the moves of a multi-target run, as an event port.
cosim_add_subdirs(law service tests)
