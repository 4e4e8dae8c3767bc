# kinsim_pcl_sources(SOURCE...): compile these sources (and only these) with PCL's definitions and
# include folders, the folders as system headers so that PCL's warnings stay out of ours. Call it
# after find_package(PCL ...), from the folder that builds the sources. (-isystem /usr/include
# would break the standard library's #include_next, so it is skipped.)
function(kinsim_pcl_sources)
  set(flags ${PCL_DEFINITIONS})
  foreach(dir ${PCL_INCLUDE_DIRS})
    if(NOT dir STREQUAL "/usr/include")
      list(APPEND flags "-isystem${dir}")
    endif()
  endforeach()
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${flags}")
endfunction()
