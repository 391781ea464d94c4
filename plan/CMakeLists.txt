# The run plan: a run (a scene, a solver, overrides), its stamp and the
# runner, the job pool; `conduct`, the main job's work on its scenes, which
# ./Allrun calls once.
add_library(impact_plan src/run.cpp src/runner.cpp src/pool.cpp)
add_library(impact::plan ALIAS impact_plan)
target_include_directories(impact_plan PUBLIC include)
target_compile_features(impact_plan PUBLIC cxx_std_20)
target_link_libraries(impact_plan PRIVATE impact::h5 impact::warnings)

add_executable(conduct app/conduct_main.cpp)
target_link_libraries(conduct PRIVATE impact::plan impact::scene CLI11::CLI11 impact::warnings)
