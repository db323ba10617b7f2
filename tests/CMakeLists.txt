cosim_add_subdirs(protocol transport runtime integration netns)
