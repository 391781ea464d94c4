# The speed/accuracy study (./Allrun --study), always built: bench/study.toml is its plan.
add_executable(study study/main.cpp study/plan.cpp study/execute.cpp study/measure.cpp study/figures.cpp)
target_link_libraries(study PRIVATE impact::compare impact::plan impact::scene CLI11::CLI11 tomlplusplus::tomlplusplus
  impact::warnings)
target_compile_definitions(study PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPACT_BUILD_DIR="${PROJECT_BINARY_DIR}")

if(IMPACT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  # Benchmarks: run by hand (build/bench/bench_sph), never by ctest.
  add_executable(bench_sph bench_sph.cpp)
  target_link_libraries(bench_sph PRIVATE impact::sph benchmark::benchmark impact::fast)
  target_compile_definitions(bench_sph PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The pair pass against the machine's measured bandwidth and peak flops
  # (run by hand: build/bench/pair_pass).
  add_executable(pair_pass pair_pass.cpp)
  target_link_libraries(pair_pass PRIVATE impact::sph CLI11::CLI11 OpenMP::OpenMP_CXX impact::fast impact::warnings)
  target_compile_definitions(pair_pass PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The scheme's energy loss on a standing wave, with its energy budget per
  # term (run by hand: build/bench/standing_wave --help).
  add_executable(standing_wave standing_wave.cpp)
  target_link_libraries(standing_wave PRIVATE impact::sph CLI11::CLI11 impact::fast impact::warnings)
  target_compile_definitions(standing_wave PRIVATE IMPACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
