find_package(GTest REQUIRED)
include(GoogleTest)

if(NOT HYBRIDYN_HAVE_GENERATOR)
  message(WARNING "hybridyn: tests need the generator (GiNaC, OpenSSL); not building them")
  return()
endif()

add_executable(hybridyn_tests test_generated_terms.cpp test_3prs_rrp.cpp test_generator.cpp)
target_link_libraries(hybridyn_tests PRIVATE hybridyn_models hybridyn_genlib GTest::gtest_main)
target_compile_definitions(hybridyn_tests PRIVATE HYBRIDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hybridyn_tests DISCOVERY_TIMEOUT 60)

# The checked-in generated/ must equal a fresh generation, and the build (which
# regenerates in place) must not have had to change what git holds.
foreach(m IN LISTS HYBRIDYN_MODELS)
  add_test(NAME generated_is_fresh.${m}
           COMMAND hybridyn-gen ${PROJECT_SOURCE_DIR}/models/${m}.yaml --out ${PROJECT_SOURCE_DIR}/generated --check --quiet)
endforeach()
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME generated_is_committed
           COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} diff --exit-code --stat -- generated)
endif()
