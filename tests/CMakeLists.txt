# Each tests/<area>/<tier>_<name>.cpp is one GoogleTest executable test_<area>_<name>,
# labelled by its tier: unit, stage (a tiny case in-process) or validation (one published
# or analytic case, source named in the file). Run one tier: ctest -L validation.
include(GoogleTest)
# Per-test limit; the property overrides ctest --timeout. ASan and UBSan slow the stage chain
# several times (docs/hardening.md), so the sanitizer build allows 30 min.
if(GW_SANITIZE)
  set(GW_TEST_TIMEOUT 1800)
else()
  set(GW_TEST_TIMEOUT 600)
endif()
file(GLOB GW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
foreach(src ${GW_TEST_SOURCES})
  get_filename_component(area ${src} DIRECTORY)
  get_filename_component(area ${area} NAME)
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^(unit|stage|validation)_" tier_prefix ${name})
  if(NOT tier_prefix)
    message(FATAL_ERROR "test file ${src}: name must start with unit_, stage_ or validation_")
  endif()
  string(REGEX REPLACE "_$" "" tier ${tier_prefix})
  set(target test_${area}_${name})
  add_executable(${target} ${src})
  # tests_<tier>: every test executable of one tier (make test-sanitize builds two tiers only).
  if(NOT TARGET tests_${tier})
    add_custom_target(tests_${tier})
  endif()
  add_dependencies(tests_${tier} ${target})
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main gw_common gw_motion gw_relmotion gw_deckflow
                        gw_loads gw_structcheck)
  target_compile_definitions(${target} PRIVATE GW_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GW_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${area}." PROPERTIES LABELS ${tier} TIMEOUT ${GW_TEST_TIMEOUT}
                       WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
