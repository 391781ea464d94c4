# The Eulerian case: the OpenFOAM template lives beside this file; the
# foam-settings command writes its caseSettings dictionary from a scene.
# The case's contract with its readers (header only): caseSettings keys,
# function objects, the COMPLETE marker.
add_library(impact_foam_schema INTERFACE)
add_library(impact::foam_schema ALIAS impact_foam_schema)
target_include_directories(impact_foam_schema INTERFACE include)

add_library(impact_foam_settings src/case_settings.cpp)
add_library(impact::foam_settings ALIAS impact_foam_settings)
target_include_directories(impact_foam_settings PUBLIC src)
target_compile_features(impact_foam_settings PUBLIC cxx_std_20)
target_link_libraries(impact_foam_settings PUBLIC impact::scene impact::foam_schema PRIVATE impact::warnings)

# case-value DICT KEY...: caseSettings' entries for the case's scripts.
add_executable(case-value src/case_value_main.cpp)
target_link_libraries(case-value PRIVATE impact::foam_schema impact::scene impact::warnings)

add_executable(foam-settings src/foam_settings_main.cpp)
target_link_libraries(foam-settings PRIVATE impact::foam_settings CLI11::CLI11 impact::warnings)

# The suite's own compressible solver, where the OpenFOAM source is at hand.
if(NOT IMPACT_SANITIZE)
  add_subdirectory(solvers)
endif()
