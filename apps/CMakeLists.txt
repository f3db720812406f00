add_subdirectory(cli)
add_subdirectory(oitbench)
add_subdirectory(oitbench-view)
