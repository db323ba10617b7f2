cosim_add_subdirs(transport runtime integration netns)
