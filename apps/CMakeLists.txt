add_subdirectory(kinsim)
