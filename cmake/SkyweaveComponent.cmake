# skyweave_add_component(NAME SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...] [TESTS ...] [TEST_DEPS ...])
# One static library per component (skyweave_<name>, alias skyweave::<name>), the project's warnings (errors with
# SKYWEAVE_WERROR), public headers under include/skyweave/, and, with SKYWEAVE_BUILD_TESTS, one gtest executable
# for the component's *_test.cpp files, whose tests carry the component's name as their ctest label (`ctest -L io`;
# make tsan picks components that way). Installed and exported as skyweave::<name> (cmake/SkyweaveInstall.cmake).
if(SKYWEAVE_WERROR)
  set(SKYWEAVE_WARNINGS -Wall -Wextra -Werror -Wpedantic -Wshadow -Wnon-virtual-dtor)
else()
  set(SKYWEAVE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
endif()

function(skyweave_target_defaults target)
  target_compile_options(${target} PRIVATE ${SKYWEAVE_WARNINGS} -ffp-contract=off)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()

function(skyweave_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;TESTS;TEST_DEPS" ${ARGN})
  add_library(skyweave_${name} STATIC ${ARG_SOURCES})
  add_library(skyweave::${name} ALIAS skyweave_${name})
  set_target_properties(skyweave_${name} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(skyweave_${name} PUBLIC cxx_std_20)  # the headers are C++20, for users of the package too
  skyweave_target_defaults(skyweave_${name})
  target_include_directories(skyweave_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(skyweave_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  if(SKYWEAVE_BUILD_TESTS AND ARG_TESTS)
    add_executable(skyweave_${name}_tests ${ARG_TESTS})
    skyweave_target_defaults(skyweave_${name}_tests)
    target_include_directories(skyweave_${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(skyweave_${name}_tests PRIVATE skyweave_${name} ${ARG_TEST_DEPS} GTest::gtest_main GTest::gmock)
    gtest_discover_tests(skyweave_${name}_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "SKYWEAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS ${name})
  endif()
endfunction()
