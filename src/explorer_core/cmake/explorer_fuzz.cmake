# explorer_add_fuzzer(NAME SOURCE LIBRARIES...): a libFuzzer harness (docs/RELIABILITY.md), built only
# when the workspace is configured with -DEXPLORER_FUZZ=ON and clang; the normal gcc build never
# sees it. scripts/bench fuzz configures such a tree (build_fuzz/ devel_fuzz/) and runs every
# target whose name starts with fuzz_.
function(explorer_add_fuzzer name source)
  if(NOT EXPLORER_FUZZ)
    return()
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EXPLORER_FUZZ=ON needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} ${ARGN})
endfunction()
