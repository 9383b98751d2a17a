find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE DRIFTLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ins/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/estimators/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(driftlab_tests ${DRIFTLAB_TEST_SOURCES})
target_include_directories(driftlab_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(driftlab_tests PRIVATE ${DRIFTLAB_WARNINGS})
find_package(nlohmann_json 3 REQUIRED)
# matio: the .mat tests write their own small MATLAB logs.
target_link_libraries(driftlab_tests PRIVATE driftlab::core GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json PkgConfig::MATIO)
target_compile_definitions(driftlab_tests PRIVATE
  DRIFTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DRIFTLAB_CLI="$<TARGET_FILE:driftlab>")
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib QUIET)
if(GeographicLib_FOUND)
  target_link_libraries(driftlab_tests PRIVATE ${GeographicLib_LIBRARIES})
  target_include_directories(driftlab_tests PRIVATE ${GeographicLib_INCLUDE_DIRS})
  target_compile_definitions(driftlab_tests PRIVATE DRIFTLAB_HAVE_GEOGRAPHICLIB=1)
endif()
add_dependencies(driftlab_tests driftlab)
gtest_discover_tests(driftlab_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Tests of the Ceres back-end link the solvers target (the only one that links Ceres).
file(GLOB DRIFTLAB_SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solvers/*.cpp)
if(TARGET driftlab_solvers AND DRIFTLAB_SOLVER_TEST_SOURCES)
  add_executable(driftlab_solver_tests ${DRIFTLAB_SOLVER_TEST_SOURCES})
  target_include_directories(driftlab_solver_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(driftlab_solver_tests PRIVATE ${DRIFTLAB_WARNINGS})
  target_link_libraries(driftlab_solver_tests PRIVATE driftlab::solvers GTest::gtest GTest::gtest_main)
  target_compile_definitions(driftlab_solver_tests PRIVATE
    DRIFTLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DRIFTLAB_CLI="$<TARGET_FILE:driftlab>")
  add_dependencies(driftlab_solver_tests driftlab)
  gtest_discover_tests(driftlab_solver_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The layering check (tools/check_layering.py): the tree has no forbidden include, and the
# checker itself finds one of each kind in a tree made to have them.
find_program(DRIFTLAB_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DRIFTLAB_PYTHON3)
  find_program(DRIFTLAB_PYTHON3 NAMES python3)
endif()
add_test(NAME Layering.SourceTreeHasNoForbiddenInclude
         COMMAND ${DRIFTLAB_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/check_layering.py ${CMAKE_SOURCE_DIR})
add_test(NAME Layering.CheckerFindsEachKindOfForbiddenInclude
         COMMAND ${DRIFTLAB_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/check_layering.py --self-test)
