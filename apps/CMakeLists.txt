add_subdirectory(oitbench)
