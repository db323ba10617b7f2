# The regulator that runs plans made by the planner process (issue 18).
cosim_add_subdirs(service)
