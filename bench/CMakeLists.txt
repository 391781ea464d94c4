# Benchmarks: run by hand (build/bench/bench_sph), never by ctest.
add_executable(bench_sph bench_sph.cpp)
target_link_libraries(bench_sph PRIVATE impact::sph benchmark::benchmark impact::fast)
target_compile_definitions(bench_sph PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The scheme's energy loss on a standing wave (run by hand: build/bench/standing_wave [periods]).
add_executable(standing_wave standing_wave.cpp)
target_link_libraries(standing_wave PRIVATE impact::sph impact::fast)
