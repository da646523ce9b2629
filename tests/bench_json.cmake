# The benchmark program honours Google Benchmark's standard output flags:
# --benchmark_format=json gives one JSON document on standard output (the
# ratio table goes to standard error), with the benchmark that was asked for.
#   cmake -DBENCH=<hybridyn_bench> -P bench_json.cmake
execute_process(COMMAND ${BENCH} --benchmark_filter=^Generated/gravity$ --benchmark_min_time=0.01
                        --benchmark_format=json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hybridyn_bench failed (${rc}):\n${err}")
endif()
string(JSON name ERROR_VARIABLE bad GET "${out}" benchmarks 0 name)
if(bad OR NOT name STREQUAL "Generated/gravity")
  message(FATAL_ERROR "--benchmark_format=json did not give the benchmarks as JSON (${bad}):\n${out}")
endif()
string(JSON unit GET "${out}" benchmarks 0 time_unit)
if(NOT err MATCHES "medians \\(ns\\) and ratios, same run:\n  Generated/gravity +[0-9.]+")
  message(FATAL_ERROR "no ratio table on standard error:\n${err}")
endif()
message(STATUS "JSON output with ${name} (${unit}); ratio table on standard error")
