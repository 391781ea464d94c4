# Warnings as an interface target: link impact::warnings to opt in.
add_library(impact_warnings INTERFACE)
add_library(impact::warnings ALIAS impact_warnings)
target_compile_options(impact_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)

# Optimisation for the hot path, as an interface target too.
add_library(impact_fast INTERFACE)
add_library(impact::fast ALIAS impact_fast)
target_compile_options(impact_fast INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<CONFIG:Release>>:-O3 -march=native -fno-math-errno -fno-trapping-math>)
